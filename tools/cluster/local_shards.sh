#!/bin/bash
# Run a grid as N shards on this machine, one after another (or in parallel
# with PARALLEL=1), then merge: a dry run of the cluster workflow.
#   tools/cluster/local_shards.sh grid.toml 4 out/sweep-local
set -euo pipefail
GRID=${1:?usage: local_shards.sh GRID.toml N OUTDIR}
N=${2:-2}
OUT=${3:-out/sweep-local}
ECODRIVE=${ECODRIVE:-ecodrive}
pids=()
for I in $(seq 1 "$N"); do
    DIR=$(printf '%s/shard-%04d-of-%d' "$OUT" "$I" "$N")
    if [ "${PARALLEL:-0}" = 1 ]; then
        "$ECODRIVE" sweep --grid "$GRID" --shard "$I/$N" --threads 1 --quiet --out "$DIR" >/dev/null &
        pids+=($!)
    else
        "$ECODRIVE" sweep --grid "$GRID" --shard "$I/$N" --quiet --out "$DIR" >/dev/null
    fi
done
for p in "${pids[@]}"; do wait "$p"; done
"$ECODRIVE" sweep merge "$OUT"/shard-*-of-"$N" --out "$OUT/merged"
