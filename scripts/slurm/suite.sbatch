#!/usr/bin/env bash
# A Slurm job array: one shard of an elbench suite's cells per array task.
#   sbatch --array=0-9 scripts/slurm/suite.sbatch configs/suite.yaml 10 results/suite
# then, once every task is done (e.g. sbatch --dependency=afterok:JOBID ...):
#   build/apps/elbench/elbench suite configs/suite.yaml --out results/suite
# ranks from the cells the tasks wrote; no merge step. A task that died is
# simply resubmitted: the cells it wrote are reused.
#SBATCH --job-name=elbench-suite
#SBATCH --cpus-per-task=1
#SBATCH --time=02:00:00
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: sbatch --array=0-(N-1) scripts/slurm/suite.sbatch SUITE.yaml N OUT_DIR [elbench suite options: --plugin ...]" >&2; exit 2; }
suite=$1 shards=$2 out=$3
shift 3
: "${SLURM_ARRAY_TASK_ID:?run this as a job array: sbatch --array=0-$((shards - 1)) ...}"
root="${SLURM_SUBMIT_DIR:-$(pwd)}"
elbench="$root/build/apps/elbench/elbench"   # build once on the login node: scripts/setup && cmake --build build
exec "$elbench" suite "$suite" --out "$out" --shard "$SLURM_ARRAY_TASK_ID/$shards" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" --quiet "$@"
