#!/usr/bin/env bash
# Installs the Debian 12 packages drumseg needs, only those that are missing.
# Runs as root, or through sudo when available. Idempotent and quiet when all
# is present.
set -euo pipefail
pkgs=(build-essential cmake pkg-config libeigen3-dev libgsl-dev
      libboost-program-options-dev libboost-iostreams-dev libhdf5-dev zlib1g-dev
      gnuplot-nox libgnuplot-iostream-dev libgtest-dev libbenchmark-dev
      nlohmann-json3-dev python3-h5py python3-numpy
      pybind11-dev python3-dev python3-pytest python3-matplotlib parallel
      lammps  # lmp, for the export tests that run an exported deck (~1 min to install)
      clang libclang-rt-dev libomp-dev)  # scripts/sanitize.sh and fuzz.sh: ASan/UBSan, libFuzzer, clang's OpenMP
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
