#!/usr/bin/env bash
# Trains models/default from scratch: the classifier, the feature net and the non-feature
# net of configs/cpu.yaml, on the train split (datasets/splits/train.txt) at four noise levels
# plus 300 procedural CAD-like shapes and 100 smooth ones with thin parts (five of them held
# out for validation), then writes models/default/manifest.json.
# About 2.5 hours on 2 cores (the run in models/training/cpu: 107, 28 and 28 minutes of
# training by the seconds column of its metrics.csv; the classifier shared the machine for part
# of its run, and alone takes about 16). Checkpoints go to build/runs/cpu every epoch; run
# the script again after an interruption and it resumes where it stopped.
#   scripts/train_default.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash datasets/get_meshes.sh >/dev/null
bash scripts/build.sh -DDFNF_BUILD_TESTS=OFF -DDFNF_BUILD_BENCH=OFF
levels=0.005,0.01,0.015,0.02
shapes=300   # procedural CAD-like shapes beside the train split (ground_truth/procedural_cad.h)
smooth=100   # smooth solids with thin parts, the classifier's negatives (ground_truth/procedural_smooth.h)
# A dataset from another recipe (no or other procedural shapes) is rebuilt.
recipe=build/datasets/train/dataset.yaml
{ grep -qx "  count: $shapes" $recipe && grep -qx "  smooth_count: $smooth" $recipe &&
  grep -qx "  pair_rule: across" $recipe; } 2>/dev/null ||
  ./build/train/dfnf-dataset --config configs/dataset.yaml --split datasets/splits/train.txt \
    --output build/datasets/train --levels "$levels" --procedural "$shapes" --procedural-smooth "$smooth"
# A run interrupted on another machine continues from the checkpoints committed under
# models/training/cpu (scripts/save_training.sh), when build/runs/cpu has none of its own.
if [ ! -d build/runs/cpu ] && [ -d models/training/cpu ]; then
  mkdir -p build/runs && cp -r models/training/cpu build/runs/cpu
fi
resume=()
[ -d build/runs/cpu ] && resume=(--resume)
./build/train/dfnf-train --config configs/cpu.yaml "${resume[@]}"
out=models/default
for kind in classifier feature nonfeature; do
  mkdir -p "$out/$kind"
  cp "build/runs/cpu/$kind/best.pt" "build/runs/cpu/$kind/config.yaml" "build/runs/cpu/$kind/metrics.csv" \
    "build/runs/cpu/$kind/loss.png" "$out/$kind/"
  rm -f "$out/$kind/checkpoint.pt"
done
./build/infer/dfnf-info --write-manifest "$out" --config configs/cpu.yaml --split datasets/splits/train.txt \
  --levels "$levels" --procedural "$shapes" --procedural-smooth "$smooth" --commit "$(git rev-parse --short HEAD 2>/dev/null || echo unknown)"
./build/infer/dfnf-info --check "$out"
