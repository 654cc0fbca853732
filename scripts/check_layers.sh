#!/usr/bin/env bash
# Checks that no layer of libdfnf/ includes a layer above it, and that only the learning
# layer's headers include LibTorch where nothing below needs it:
#   dfnf_core (core io geometry filter noise patch) < dfnf_data (ground_truth data)
#   < dfnf_evaluation (metrics baselines render) < dfnf_learning (nn train infer comparison).
# Prints each offending include and exits 1; run by ctest (test_layers).
#   scripts/check_layers.sh
set -euo pipefail
cd "$(dirname "$0")/../libdfnf"
layer_of() {
  case "$1" in
    core|io|geometry|filter|noise|patch) echo 0 ;;
    ground_truth|data) echo 1 ;;
    metrics|baselines|render) echo 2 ;;
    nn|train|infer|comparison) echo 3 ;;
    *) echo "check_layers.sh: folder libdfnf/$1 is in no layer" >&2; exit 2 ;;
  esac
}
status=0
for dir in */; do
  dir=${dir%/}
  own=$(layer_of "$dir")
  while IFS=: read -r file line text; do
    included=$(sed -E 's/.*#include "([a-z_]+)\/.*/\1/' <<<"$text")
    [ "$included" = "$text" ] && continue
    if [ "$(layer_of "$included")" -gt "$own" ]; then
      echo "libdfnf/$file:$line: $dir (layer $own) includes $included (layer $(layer_of "$included"))"
      status=1
    fi
  done < <(grep -rn '^#include "[a-z_]*/' "$dir" || true)
  if [ "$own" -lt 3 ] && grep -rln '<torch/' "$dir" >/dev/null; then
    grep -rn '<torch/' "$dir" | sed 's/^/libdfnf\//; s/$/  (LibTorch below the learning layer)/'
    status=1
  fi
done
[ $status -eq 0 ] && echo "check_layers.sh: every include points to the same layer or one below"
exit $status
