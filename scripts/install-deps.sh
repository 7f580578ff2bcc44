#!/usr/bin/env bash
# Installs the Debian 12 packages drumseg needs, only those that are missing.
# Runs as root, or through sudo when available. Idempotent and quiet when all
# is present.
set -euo pipefail
# Usage: scripts/install-deps.sh [run|all]   run: what the drumseg executable
# needs to build and run the main job (scripts/quickstart.sh); all (default):
# also the tests, benchmarks, Python module, sanitizers, fuzzers and peers.
run_pkgs=(build-essential cmake pkg-config libeigen3-dev libgsl-dev
      libboost-program-options-dev libboost-iostreams-dev libboost-filesystem-dev libhdf5-dev zlib1g-dev libisal-dev
      gnuplot-nox libgnuplot-iostream-dev nlohmann-json3-dev)
pkgs=("${run_pkgs[@]}" libgtest-dev libbenchmark-dev python3-h5py python3-numpy
      pybind11-dev python3-dev python3-pytest python3-matplotlib parallel
      lammps  # lmp, for the export tests that run an exported deck (~1 min to install)
      chromium  # tests/report_render_test.py: the report's HTML rendered headless
      paraview python3-paraview xvfb  # tests/python/test_paraview.py: pvbatch reads and renders the XDMF sidecar
      slurm-wlm munge  # tests/python/test_sweep_jobs.py: a one-node cluster runs an emitted job list
      clang libclang-rt-dev libomp-dev)  # scripts/sanitize.sh and fuzz.sh: ASan/UBSan, libFuzzer, clang's OpenMP
case "${1:-all}" in
  run) pkgs=("${run_pkgs[@]}") ;;
  all) ;;
  *) echo "install-deps: unknown set '$1'; allowed: run, all" >&2; exit 2 ;;
esac
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "install-deps: installing ${missing[*]}" >&2
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
