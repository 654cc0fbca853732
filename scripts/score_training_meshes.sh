#!/usr/bin/env bash
# Scores dfnf on training meshes drawn afresh (seed 7, not the training data's 1; 1 % noise,
# 20,000 points): the clouds on which the inference's own parameters (plane voting, the
# position update) are chosen, so that the test split is never tuned on. For each mesh it runs
# dfnf-infer with --normals-only and with kappa = 6, scores both with dfnf-eval, and prints the
# surface-GT MSAE single shot / after filtering and the RMSE (x1e-3), per mesh and the mean.
#   scripts/score_training_meshes.sh SET [dfnf-infer options...]
# SET: cad (anchor cheese oblong mpi), poly (icosahedron tetrahedron blade dragknob) or
# smooth (bunny00 armadillo bear cow dino homer knot1). Needs a build (scripts/build.sh; the
# binaries of $DFNF_BUILD_DIR, default build/).
# Writes build/tuning/SET/ (the clouds) and build/tuning/SET/runs/ (the results).
set -euo pipefail
cd "$(dirname "$0")/.."
set_name=${1:?usage: scripts/score_training_meshes.sh cad|poly|smooth [dfnf-infer options...]}
shift
case "$set_name" in
  cad) meshes="anchor cheese oblong mpi" ;;
  poly) meshes="icosahedron tetrahedron blade dragknob" ;;
  smooth) meshes="bunny00 armadillo bear cow dino homer knot1" ;;
  *) echo "unknown set '$set_name': use cad, poly or smooth" >&2; exit 2 ;;
esac
bin=${DFNF_BUILD_DIR:-build}
for tool in dfnf-dataset dfnf-infer dfnf-eval; do
  [ -x "$bin/train/$tool" ] || [ -x "$bin/infer/$tool" ] || { echo "$bin/*/$tool missing: run scripts/build.sh" >&2; exit 1; }
done
data=build/tuning/$set_name
runs=$data/runs
mkdir -p "$runs"
if [ ! -f "$data/manifest.tsv" ]; then
  tr ' ' '\n' <<<"$meshes" > "$data.split.txt"
  sed -e "s#^  split: .*#  split: $data.split.txt#" -e "s#^  output: .*#  output: $data#" -e 's#^  seed: .*#  seed: 7#' \
    configs/dataset.yaml > "$data.dataset.yaml"
  "$bin/train/dfnf-dataset" --config "$data.dataset.yaml" --levels 0.01 >/dev/null
fi
for mesh in $meshes; do
  noisy=$data/$mesh/noise_0.01.ply
  "$bin/infer/dfnf-infer" --input "$noisy" --output "$runs/${mesh}_single.ply" --normals-only "$@" >/dev/null 2>&1
  "$bin/infer/dfnf-infer" --input "$noisy" --output "$runs/${mesh}_filtered.ply" "$@" >/dev/null 2>&1
  for run in single filtered; do
    "$bin/infer/dfnf-eval" --dataset "$data" --mesh "$mesh" --result "$runs/${mesh}_$run.ply" \
      --json "$runs/${mesh}_$run.json" >/dev/null
  done
done
python3 - "$runs" $meshes <<'PY'
import json, sys
runs, meshes = sys.argv[1], sys.argv[2:]
total = [0.0, 0.0, 0.0]
for mesh in meshes:
    single = json.load(open(f"{runs}/{mesh}_single.json"))
    filtered = json.load(open(f"{runs}/{mesh}_filtered.json"))
    row = (single["normals_surface_gt"]["msae"], filtered["normals_surface_gt"]["msae"], filtered["rmse_e3"])
    total = [t + r for t, r in zip(total, row)]
    print("%-12s single %.4f  after %.4f  RMSE %.3f" % ((mesh,) + row))
print("%-12s single %.4f  after %.4f  RMSE %.3f" % (("mean",) + tuple(t / len(meshes) for t in total)))
PY
