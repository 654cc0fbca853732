#!/usr/bin/env bash
# Scores dfnf on training meshes drawn afresh (seed 7, not the training data's 1; 1 % noise
# unless DFNF_NOISE says otherwise, 20,000 points): the clouds on which the inference's own parameters (plane voting, the
# position update) are chosen, so that the test split is never tuned on. For each mesh it runs
# dfnf-infer with --normals-only and with kappa = 6, scores both with dfnf-eval, and prints the
# surface-GT MSAE single shot / after filtering and the RMSE (x1e-3), per mesh and the mean.
#   scripts/score_training_meshes.sh SET [dfnf-infer options...]
# SET: cad (anchor cheese oblong mpi), poly (icosahedron tetrahedron blade dragknob),
# smooth (bunny00 armadillo bear cow dino homer knot1), or shapes no network has seen:
# heldout-cad (procedural CAD-like shapes cad7-0000..0007) and heldout-smooth (procedural
# smooth shapes smooth7-0000..0004), drawn with seed 7 where training draws seed 1. Needs a
# build (scripts/build.sh; the binaries of $DFNF_BUILD_DIR, default build/).
# env DFNF_NOISE: the noise level as a fraction of the diagonal (default 0.01).
# env DFNF_POINTS: area samples per mesh, for clouds as sparse as a small scan, in folders of
#     their own (build/tuning/SET-ptsN/); unset, configs/dataset.yaml's num_points (20,000).
# env DFNF_FILTERED_ONLY=1: skip the --normals-only runs (their MSAE column then reads nan).
# env DFNF_DRAW_ONLY=1: draw the clouds (if not drawn yet) and stop, scoring nothing.
# env DFNF_SCAN_VIEWPOINTS=N: virtual scans from N viewpoints (noise along the lines of sight,
#     occlusion, grazing samples dropped) instead of area samples; 0 (the default) = area samples.
# Writes build/tuning/SET/ (the clouds; build/tuning/SET-scanN/ for virtual scans) and
# .../runs-LEVEL/ (the results).
set -euo pipefail
cd "$(dirname "$0")/.."
set_name=${1:?usage: scripts/score_training_meshes.sh cad|poly|smooth|heldout-cad|heldout-smooth [dfnf-infer options...]}
shift
# The held-out sets are procedural shapes alone: no split, every noise level per shape.
cad_count=0 smooth_count=0
case "$set_name" in
  cad) meshes="anchor cheese oblong mpi" ;;
  poly) meshes="icosahedron tetrahedron blade dragknob" ;;
  smooth) meshes="bunny00 armadillo bear cow dino homer knot1" ;;
  heldout-cad) cad_count=8 meshes=$(printf "cad7-%04d " 0 1 2 3 4 5 6 7) ;;
  heldout-smooth) smooth_count=5 meshes=$(printf "smooth7-%04d " 0 1 2 3 4) ;;
  *) echo "unknown set '$set_name': use cad, poly, smooth, heldout-cad or heldout-smooth" >&2; exit 2 ;;
esac
bin=${DFNF_BUILD_DIR:-build}
for tool in dfnf-dataset dfnf-infer dfnf-eval; do
  [ -x "$bin/train/$tool" ] || [ -x "$bin/infer/$tool" ] || { echo "$bin/*/$tool missing: run scripts/build.sh" >&2; exit 1; }
done
level=${DFNF_NOISE:-0.01}
# Every set is drawn at all four levels, so that one manifest serves them. 0.01 comes first: a
# cloud's noise seed follows its level's place in the list, and 0.01 keeps the clouds that the
# baselines (scripts/tune_baselines.sh) were tuned on.
levels="0.01,0.005,0.015,0.02"
case ",$levels," in *",$level,"*) ;; *) echo "DFNF_NOISE=$level: use one of $levels" >&2; exit 2 ;; esac
viewpoints=${DFNF_SCAN_VIEWPOINTS:-0}
data=build/tuning/$set_name
points=()
if [ -n "${DFNF_POINTS:-}" ]; then
  [[ "$DFNF_POINTS" =~ ^[1-9][0-9]*$ ]] || { echo "DFNF_POINTS=$DFNF_POINTS: give a positive count of points" >&2; exit 2; }
  points=(-e "s#^  num_points: .*#  num_points: $DFNF_POINTS#")
  data=$data-pts$DFNF_POINTS
fi
[ "$viewpoints" = 0 ] || data=$data-scan$viewpoints
runs=$data/runs-$level
mkdir -p "$data"
if ! grep -q "^[^#].*	0.02	" "$data/manifest.tsv" 2>/dev/null; then
  split=$data.split.txt
  if [ $((cad_count + smooth_count)) = 0 ]; then tr ' ' '\n' <<<"$meshes" > "$split"; else split='""'; fi
  # seed 7 for the noise, the rotations and the procedural shapes alike
  sed -e "s#^  split: .*#  split: $split#" -e "s#^  output: .*#  output: $data#" -e 's#^  seed: .*#  seed: 7#' \
    -e "s#^  count: .*#  count: $cad_count#" -e "s#^  smooth_count: .*#  smooth_count: $smooth_count#" \
    -e 's#^  levels_per_shape: .*#  levels_per_shape: 0#' "${points[@]}" configs/dataset.yaml > "$data.dataset.yaml"
  "$bin/train/dfnf-dataset" --config "$data.dataset.yaml" --levels "$levels" \
    --scan-viewpoints "$viewpoints" >/dev/null
fi
[ "${DFNF_DRAW_ONLY:-0}" = 1 ] && exit 0
mkdir -p "$runs"
for mesh in $meshes; do
  noisy=$data/$mesh/noise_$level.ply
  kinds="single filtered"
  if [ "${DFNF_FILTERED_ONLY:-0}" = 1 ]; then
    kinds=filtered
    rm -f "$runs/${mesh}_single.json"
  else
    "$bin/infer/dfnf-infer" --input "$noisy" --output "$runs/${mesh}_single.ply" --normals-only "$@" >/dev/null 2>&1
  fi
  "$bin/infer/dfnf-infer" --input "$noisy" --output "$runs/${mesh}_filtered.ply" "$@" >/dev/null 2>&1
  for run in $kinds; do
    "$bin/infer/dfnf-eval" --dataset "$data" --mesh "$mesh" --level "$level" --result "$runs/${mesh}_$run.ply" \
      --json "$runs/${mesh}_$run.json" >/dev/null
  done
done
python3 - "$runs" $meshes <<'PY'
import json, sys
runs, meshes = sys.argv[1], sys.argv[2:]
total = [0.0, 0.0, 0.0]
for mesh in meshes:
    filtered = json.load(open(f"{runs}/{mesh}_filtered.json"))
    try:
        single = json.load(open(f"{runs}/{mesh}_single.json"))["normals_surface_gt"]["msae"]
    except FileNotFoundError:
        single = float("nan")
    row = (single, filtered["normals_surface_gt"]["msae"], filtered["rmse_e3"])
    total = [t + r for t, r in zip(total, row)]
    print("%-12s single %.4f  after %.4f  RMSE %.3f" % ((mesh,) + row))
print("%-12s single %.4f  after %.4f  RMSE %.3f" % (("mean",) + tuple(t / len(meshes) for t in total)))
PY
