#!/usr/bin/env bash
# Runs the job list of `drumseg sweep --emit-jobs` as a Slurm job array: array
# task k runs line k of the list (one `drumseg simulate` run). The same list
# runs on one machine with GNU parallel (`parallel -j 4 < jobs.txt`).
#
#   drumseg sweep --Phi 0.3:0.98:0.05 --mu 0.1,0.28 --duration 60 --out sweep --emit-jobs > jobs.txt
#   sbatch --array=1-$(wc -l < jobs.txt) scripts/slurm_sweep.sh jobs.txt
#   # when the array is done: the same sweep command without --emit-jobs
#   # skips the finished runs and writes sweep/sweep.json; then
#   drumseg report sweep/*.h5 --out sweep-report
#
# A task stopped by its time limit leaves a resumable file: emitting the list
# again gives only the unfinished runs, with --resume. Give the sweep
# --threads N for N OpenMP threads per run and submit with
# --cpus-per-task=N. Paths in the list are as the sweep saw them: submit from
# the same directory (or give the sweep an absolute --out). The #SBATCH lines
# below are defaults; sbatch options on the command line override them.
#SBATCH --job-name=drumseg-sweep
#SBATCH --cpus-per-task=1
#SBATCH --time=24:00:00
#SBATCH --output=drumseg-sweep-%A_%a.log
set -euo pipefail
list=${1:?usage: sbatch --array=1-N scripts/slurm_sweep.sh JOB_LIST}
task=${SLURM_ARRAY_TASK_ID:?not a Slurm array task: submit with sbatch --array=1-N}
[ -r "$list" ] || { echo "slurm_sweep: cannot read the job list $list" >&2; exit 2; }
line=$(sed -n "${task}p" "$list")
[ -n "$line" ] || { echo "slurm_sweep: $list has no line $task ($(wc -l < "$list") jobs)" >&2; exit 2; }
export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
echo "slurm_sweep: task $task of $list: $line" >&2
eval "exec $line"
