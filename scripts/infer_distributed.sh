#!/usr/bin/env bash
# dfnf-infer over N local ranks (c10d ProcessGroupGloo over a TCPStore on 127.0.0.1): the
# cloud is held in spatial tiles (--tile-points, 500000 unless given) and rank r runs the tiles
# t with t mod N = r; rank 0 reads the input and writes the output, in input order. Every
# argument after N goes to dfnf-infer.
#
#   scripts/infer_distributed.sh 2 -i scan.ply -o filtered.ply --tile-points 200000
#
# Across machines, start one dfnf-infer per rank yourself, with the same arguments, the same
# MASTER_ADDR (rank 0's address) and MASTER_PORT, its own RANK and the common WORLD_SIZE; the
# tiles' folder (--tiles, default OUTPUT.tiles) must be one that every machine mounts
# (docs/method.md, "Tiles"). Threads per rank: --threads, default all cores.
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:?usage: scripts/infer_distributed.sh N [dfnf-infer arguments...]}
shift
[[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "infer_distributed.sh: N must be a positive integer, not '$n'" >&2; exit 2; }
binary=${DFNF_BUILD_DIR:-build}/infer/dfnf-infer
[[ -x "$binary" ]] || { echo "infer_distributed.sh: $binary not found: build first (scripts/build.sh)" >&2; exit 2; }
export MASTER_ADDR=${MASTER_ADDR:-127.0.0.1}
export MASTER_PORT=${MASTER_PORT:-29501}
export WORLD_SIZE=$n
pids=()
trap 'kill -INT "${pids[@]}" 2>/dev/null; wait' INT TERM
for ((rank = 0; rank < n; rank++)); do
  RANK=$rank "$binary" "$@" &
  pids+=($!)
done
status=0
for pid in "${pids[@]}"; do wait "$pid" || status=$?; done
exit $status
