#!/usr/bin/env bash
# Data-parallel training with N local ranks (c10d ProcessGroupGloo over a TCPStore on
# 127.0.0.1). Every argument after N goes to dfnf-train.
#
#   scripts/train_distributed.sh 2 --config configs/cpu.yaml --models nonfeature
#
# Across machines, start one dfnf-train per rank yourself, on each machine, with the same
# MASTER_ADDR (rank 0's address) and MASTER_PORT, its own RANK and the common WORLD_SIZE:
#   MASTER_ADDR=10.0.0.1 MASTER_PORT=29500 RANK=1 WORLD_SIZE=2 build/train/dfnf-train -c configs/cpu.yaml
# (docs/training.md, "Training across processes and machines"). Threads per rank: --threads, default all cores.
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:?usage: scripts/train_distributed.sh N [dfnf-train arguments...]}
shift
[[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "train_distributed.sh: N must be a positive integer, not '$n'" >&2; exit 2; }
export MASTER_ADDR=${MASTER_ADDR:-127.0.0.1}
export MASTER_PORT=${MASTER_PORT:-29500}
export WORLD_SIZE=$n
pids=()
trap 'kill -INT "${pids[@]}" 2>/dev/null; wait' INT TERM
for ((rank = 0; rank < n; rank++)); do
  RANK=$rank build/train/dfnf-train "$@" &
  pids+=($!)
done
status=0
for pid in "${pids[@]}"; do wait "$pid" || status=$?; done
exit $status
