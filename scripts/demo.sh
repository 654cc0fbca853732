#!/usr/bin/env bash
# The main job on a bundled default: installs, builds (Release), then builds the labeled
# dataset of one real CAD mesh ('anchor', from the training split) at the
# paper's four noise levels and prints what it made.
#   scripts/demo.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash datasets/get_meshes.sh >/dev/null
bash scripts/build.sh -DDFNF_BUILD_TESTS=OFF -DDFNF_BUILD_BENCH=OFF
out=build/demo
mkdir -p "$out"
echo "anchor" > "$out/split.txt"
./build/train/dfnf-dataset --config configs/dataset.yaml --split "$out/split.txt" --output "$out/dataset"
echo
echo "Open $out/dataset/anchor/noise_0.01.ply in MeshLab or CloudCompare and colour it by 'label'"
echo "(feature points = 1) or 'balance'; $out/dataset/manifest.tsv lists every cloud."
