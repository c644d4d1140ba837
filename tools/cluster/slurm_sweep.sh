#!/bin/bash
# ecodrive sweep as a SLURM job array: one array task per shard.
#
#   sbatch --array=1-16 tools/cluster/slurm_sweep.sh grid.toml out/sweep
#   # when all tasks are done (or chain it: sbatch --dependency=afterok:<jobid> ...):
#   ecodrive sweep merge out/sweep/shard-*-of-16 --out out/sweep/merged
#
# Each task runs shard ${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT} of the
# grid on the CPUs SLURM gave it and writes sweep.csv, sweep.parquet,
# sweep.json and report.md into its own directory. Shards are deterministic
# slices (run index mod N), so a failed task can simply be re-submitted
# (sbatch --array=7 ...) and the merge gives the same table as one
# unsharded run.
#SBATCH --job-name=ecodrive-sweep
#SBATCH --cpus-per-task=8
#SBATCH --mem-per-cpu=500M
#SBATCH --time=01:00:00
#SBATCH --output=ecodrive-sweep-%A_%a.log
set -euo pipefail
GRID=${1:?usage: sbatch --array=1-N slurm_sweep.sh GRID.toml OUTDIR}
OUT=${2:-out/sweep}
ECODRIVE=${ECODRIVE:-ecodrive}
I=${SLURM_ARRAY_TASK_ID:?not running as a SLURM array task}
N=${SLURM_ARRAY_TASK_COUNT:?}
DIR=$(printf '%s/shard-%04d-of-%d' "$OUT" "$I" "$N")
mkdir -p "$DIR"
exec "$ECODRIVE" sweep --grid "$GRID" --shard "$I/$N" \
    --threads "${SLURM_CPUS_PER_TASK:-1}" --quiet --out "$DIR"
