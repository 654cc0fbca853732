#!/usr/bin/env bash
# The main job on a bundled default: installs, builds (Release), then filters a noisy test
# cloud with the shipped CPU models and scores it against the ground truth.
#   1. the labeled test cloud of 'fandisk' (20,000 points, 1 % noise), never trained on;
#   2. dfnf-infer with models/cpu: classify, perturb, normals, position update, kappa = 6;
#   3. dfnf-eval: normal error, RMSE and Chamfer of the input and of the result.
#   scripts/demo.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash datasets/get_meshes.sh >/dev/null
bash scripts/build.sh -DDFNF_BUILD_TESTS=OFF -DDFNF_BUILD_BENCH=OFF
out=build/demo
mkdir -p "$out"
echo "fandisk" > "$out/split.txt"
./build/train/dfnf-dataset --config configs/dataset.yaml --split "$out/split.txt" --output "$out/dataset" \
  --levels 0.01 --threads 0 >/dev/null
noisy="$out/dataset/fandisk/noise_0.01.ply"
./build/infer/dfnf-infer --model models/cpu --input "$noisy" --output "$out/fandisk_dfnf.ply"
echo
eval_args=(--dataset "$out/dataset" --mesh fandisk --level 0.01 --json /dev/null)
./build/infer/dfnf-eval "${eval_args[@]}" --result "$noisy" --method "noisy input" --positions-only --header
./build/infer/dfnf-eval "${eval_args[@]}" --result "$out/fandisk_dfnf.ply" --method "dfnf (models/cpu)"
echo
echo "Result: $out/fandisk_dfnf.ply (position, normal, score, label per input point). Open it in"
echo "MeshLab or CloudCompare next to $noisy and colour both by 'label'."
