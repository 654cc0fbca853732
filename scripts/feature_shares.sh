#!/usr/bin/env bash
# The share of feature points per training and test mesh at 1 % noise (20,000 samples), under
# the paper's mesh-level sharp set (ground_truth.crease_scale 0) and under the crease test
# (configs/dataset.yaml), as a Markdown table on stdout.
#   scripts/feature_shares.sh > docs/tuning/feature_shares.md
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/train/dfnf-dataset ] || { echo "feature_shares.sh: build first (scripts/build.sh)" >&2; exit 1; }
work=build/tuning/feature_shares
mkdir -p "$work"
grep -hv '^#' datasets/splits/train.txt datasets/splits/test.txt | grep -v '^$' > "$work/meshes.txt"
sed 's/^\(  crease_scale:\).*/\1 0/' configs/dataset.yaml > "$work/paper.yaml"
for rule in paper crease; do
  config=configs/dataset.yaml
  [ "$rule" = paper ] && config="$work/paper.yaml"
  ./build/train/dfnf-dataset --config "$config" --split "$work/meshes.txt" --output "$work/$rule" --levels 0.01 \
    --no-rotate >/dev/null
done
echo "# Feature share per mesh: the mesh-level rule and the crease test"
echo
echo "Made by \`scripts/feature_shares.sh > docs/tuning/feature_shares.md\` (the train and test"
echo "meshes at 1 % noise, 20,000 samples, unrotated): the share of noisy points that are feature"
echo "points under the paper's mesh-level sharp set (\`ground_truth.crease_scale: 0\`) and under the"
echo "crease test of \`configs/dataset.yaml\` (docs/learning.md), and the size of the sharp set Ψ."
echo
echo "| mesh | split | feature points, mesh-level rule | feature points, crease test | sharp-set points |"
echo "|---|---|---|---|---|"
awk -F'\t' '
  FNR == 1 { file++ }
  /^#/ { next }
  file == 1 { split_of[$1] = "train"; next }
  file == 2 { split_of[$1] = "test"; next }
  file == 3 { before[$1] = 100 * $7 / $6; psi_before[$1] = $9; order[++n] = $1; next }
  file == 4 { after[$1] = 100 * $7 / $6; psi_after[$1] = $9 }
  END { for (i = 1; i <= n; i++) { m = order[i]
          printf "| %s | %s | %.1f %% | %.1f %% | %d → %d |\n", m, split_of[m], before[m], after[m], psi_before[m], psi_after[m] } }
' <(grep -v '^#' datasets/splits/train.txt | grep -v '^$') <(grep -v '^#' datasets/splits/test.txt | grep -v '^$') \
  "$work/paper/manifest.tsv" "$work/crease/manifest.tsv"
