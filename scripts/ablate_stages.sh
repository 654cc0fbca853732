#!/usr/bin/env bash
# The inference's stages beyond the networks, one at a time, on the seed-7 training clouds of
# scripts/score_training_meshes.sh (never the test split). Prints a Markdown table: per set and
# variant, the mean surface-GT MSAE single shot / after filtering and the RMSE (x1e-3).
#   scripts/ablate_stages.sh [MODEL_DIR] [SET ...]     (default: models/default, cad smooth)
# Variants (dfnf-infer options):
#   default          every stage
#   no-vote          without plane voting: the networks' normals alone (a pair feature net's
#                    reported normal is still its expected-angle minimiser)
#   no-hedge         the sharp normals reported, not the hedged ones
#   no-fallback      voting at every point, also where its ball holds no second face
#   no-features      --threshold 1: the non-feature net everywhere
set -euo pipefail
cd "$(dirname "$0")/.."
model=${1:-models/default}
shift || true
sets=("$@")
[ ${#sets[@]} -gt 0 ] || sets=(cad smooth)
variants=${DFNF_ABLATE_VARIANTS:-"default no-vote no-hedge no-fallback no-features"}
flags_of() {
  case "$1" in
    default) echo "" ;;
    no-vote) echo "--no-vote" ;;
    no-hedge) echo "--sharp-normals" ;;
    no-fallback) echo "--no-fallback" ;;
    no-features) echo "--threshold 1" ;;
    *) echo "ablate_stages.sh: unknown variant '$1'" >&2; exit 2 ;;
  esac
}
echo "| set | variant | MSAE single | MSAE after filtering | RMSE (×1e-3) |"
echo "|---|---|---|---|---|"
for set in "${sets[@]}"; do
  for v in $variants; do
    # shellcheck disable=SC2046
    mean=$(bash scripts/score_training_meshes.sh "$set" --model "$model" $(flags_of "$v") | grep '^mean')
    echo "$mean" | awk -v s="$set" -v v="$v" '{ printf "| %s | %s | %s | %s | %s |\n", s, v, $3, $5, $7 }'
  done
done
