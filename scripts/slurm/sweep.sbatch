#!/usr/bin/env bash
# A Slurm job array: one shard of an elbench sweep per array task.
#   sbatch --array=0-49 scripts/slurm/sweep.sbatch configs/sweep_payload.yaml 50 results/sweep_payload
# then, once every task is done (e.g. sbatch --dependency=afterok:JOBID ...):
#   build/apps/elbench/elbench merge results/sweep_payload/shards --out results/sweep_payload
# A task that died is simply resubmitted: complete shards are skipped.
#SBATCH --job-name=elbench-sweep
#SBATCH --cpus-per-task=1
#SBATCH --time=02:00:00
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: sbatch --array=0-(N-1) scripts/slurm/sweep.sbatch SCENARIO.yaml N OUT_DIR [elbench sweep options: --plugin, --set ...]" >&2; exit 2; }
scenario=$1 shards=$2 out=$3
shift 3
: "${SLURM_ARRAY_TASK_ID:?run this as a job array: sbatch --array=0-$((shards - 1)) ...}"
root="${SLURM_SUBMIT_DIR:-$(pwd)}"
elbench="$root/build/apps/elbench/elbench"   # build once on the login node: scripts/setup && cmake --build build
exec "$elbench" sweep "$scenario" --out "$out/shards" --shard "$SLURM_ARRAY_TASK_ID/$shards" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" --quiet "$@"
