#!/usr/bin/env bash
# The noise-adaptive filtering's knobs (inference.max_shift, stop_shift, total_shift) on the
# seed-7 training clouds of scripts/score_training_meshes.sh (never the test split), against
# κ = 6 fixed passes, at several noise levels. Prints a Markdown table: per set, noise level and
# setting, the mean surface-GT MSAE single shot / after filtering and the RMSE (x1e-3).
#   scripts/tune_adaptive.sh [MODEL_DIR] [SET ...]        (default: models/default, cad smooth)
# env DFNF_ADAPTIVE_GRID: "MAX:STOP[:TOTAL] ..." (default "fixed 6:0.4 6:0.4:1 6:0.4:1.5
#     6:0.4:2"); "fixed" = κ = 6 passes, not adaptive; TOTAL left out keeps configs/infer.yaml's.
# env DFNF_NOISE_LEVELS: the levels, fractions of the diagonal (default "0.005 0.01 0.02").
# env DFNF_FILTERED_ONLY=1: only the filtered runs (the single-shot MSAE does not depend on these knobs).
set -euo pipefail
cd "$(dirname "$0")/.."
model=${1:-models/default}
shift || true
sets=("$@")
[ ${#sets[@]} -gt 0 ] || sets=(cad smooth)
grid=${DFNF_ADAPTIVE_GRID:-"fixed 6:0.4 6:0.4:1 6:0.4:1.5 6:0.4:2"}
levels=${DFNF_NOISE_LEVELS:-"0.005 0.01 0.02"}
configs=build/tuning/adaptive
mkdir -p "$configs"
echo "| set | noise | max_shift : stop_shift : total_shift | MSAE single | MSAE after filtering | RMSE (×1e-3) |"
echo "|---|---|---|---|---|---|"
for set in "${sets[@]}"; do
  for level in $levels; do
  for g in $grid; do
    if [ "$g" = fixed ]; then
      flags=(--iterations 6)
    else
      IFS=: read -r max stop total <<<"$g"
      config=$configs/${g//:/_}.yaml
      sed -e "s#^  max_shift: [^ ]*#  max_shift: $max#" -e "s#^  stop_shift: [^ ]*#  stop_shift: $stop#" \
        -e "${total:+s#^  total_shift: [^ ]*#  total_shift: $total#}" configs/infer.yaml > "$config"
      flags=(--config "$config")
    fi
    mean=$(DFNF_NOISE=$level bash scripts/score_training_meshes.sh "$set" --model "$model" "${flags[@]}" | grep '^mean')
    echo "$mean" | awk -v s="$set" -v n="$level" -v g="$g" '{ printf "| %s | %s | %s | %s | %s | %s |\n", s, n, g, $3, $5, $7 }'
  done
  done
done
