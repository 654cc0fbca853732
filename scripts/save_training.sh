#!/usr/bin/env bash
# Copies the resumable state of an unfinished scripts/train_default.sh run (each model's
# checkpoint.pt, best.pt, metrics.csv, loss.png and config.yaml under build/runs/cpu) to
# models/training/cpu, so that the run can be committed and continued on another machine:
# scripts/train_default.sh picks it up when build/runs/cpu is absent.
#   scripts/save_training.sh
set -euo pipefail
cd "$(dirname "$0")/.."
[ -d build/runs/cpu ] || { echo "save_training.sh: no run in build/runs/cpu" >&2; exit 1; }
for kind in classifier feature nonfeature; do
  src=build/runs/cpu/$kind
  [ -d "$src" ] || continue
  mkdir -p "models/training/cpu/$kind"
  for file in checkpoint.pt best.pt metrics.csv loss.png config.yaml; do
    [ -f "$src/$file" ] && cp "$src/$file" "models/training/cpu/$kind/$file"
  done
done
du -sh models/training/cpu
