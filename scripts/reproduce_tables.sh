#!/usr/bin/env bash
# Reproduces the paper's tables on the test split (meshes never trained on), every method in
# the same process on the same clouds (build/infer/dfnf-compare), and writes results/*.md with
# raw scores in results/raw/*.jsonl. The classical baselines run as configs/baselines.yaml sets
# them (tuned on training meshes by scripts/tune_baselines.sh; docs/baselines.md):
#   results/cad.md       CAD-like test meshes at 1 % and 1.5 % noise: Table 1 (normals, single
#                        shot and after filtering), Table 2 (RMSE, Chamfer, oracle, floor),
#                        classification accuracy, per-iteration MSAE/RMSE, seconds;
#   results/smooth.md    the smooth test meshes, the same tables without classification;
#   results/virtual_scans.md  every test mesh scanned from four viewpoints (occlusion, grazing
#                        samples dropped) with 0.5 % range noise: normals, RMSE, Chamfer;
#   results/density.md   fandisk at 10K, 50K and 100K points (1 % noise);
#   results/outliers.md  fandisk at 1 % noise with 0, 3, 6 and 9 % outliers;
#   results/outliers_step.md  the same with dfnf's outlier step (dfnf-infer --outliers);
#   results/unseen.md    meshes in neither split (datasets/splits/unseen.txt), CAD-like and
#                        smooth at 1 % noise: a check that the ratios hold on shapes no one
#                        tuned on;
#   results/scans.md     real scans (libcgal-demo's data/points_3) and two synthetic scans of
#                        relief shapes: harm on the clean scan, and
#                        the noise removed at 0.5 % and 1 % against the classical filters.
# About 40 minutes on 2 cores. DFNF_BUILD_DIR picks the build folder (default build/);
# DFNF_TABLES=cad,scans (a comma list of cad, smooth, virtual_scans, unseen, density, outliers, scans)
# remakes only those.
#   scripts/reproduce_tables.sh [MODEL_DIR]    (default models/default)
set -euo pipefail
cd "$(dirname "$0")/.."
model=${1:-models/default}
tables=${DFNF_TABLES:-all}
written=""
want() { [[ ",$tables," == *",all,"* || ",$tables," == *",$1,"* ]]; }
[ -n "${tables//,/}" ] || { echo "DFNF_TABLES: no table named" >&2; exit 2; }
for t in ${tables//,/ }; do
  case $t in all|cad|smooth|virtual_scans|unseen|density|outliers|scans) ;; *) echo "DFNF_TABLES: unknown table '$t'" >&2; exit 2 ;; esac
done
bash scripts/setup.sh
bash datasets/get_meshes.sh >/dev/null
bash scripts/build.sh -DDFNF_BUILD_TESTS=OFF -DDFNF_BUILD_BENCH=ON   # bench/: the scan benchmark
build=${DFNF_BUILD_DIR:-build}
bin=$build/infer/dfnf-compare
mkdir -p results/raw build/datasets
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
note() { echo "Made by \`scripts/reproduce_tables.sh $model\` ($1) at commit $commit on $(date -u +%Y-%m-%d), $(nproc) cores."; }

test_set=build/datasets/test_tables
{ want cad || want smooth || want outliers; } && [ ! -f "$test_set/manifest.tsv" ] &&
  "$build/train/dfnf-dataset" --config configs/dataset.yaml --split datasets/splits/test.txt --output "$test_set" \
    --levels 0.01,0.015 >/dev/null
# The mesh names of split files (their lines less comments and blanks); of a split file's
# "# CAD-like" and "# smooth" groups, comma-separated.
meshes_of() { grep -hv -e '^#' -e '^$' "$@"; }
cad_group() { sed -n '/^# CAD/,/^# smooth/p' "$1" | meshes_of | paste -sd, -; }
smooth_group() { sed -n '/^# smooth/,$p' "$1" | meshes_of | paste -sd, -; }
cad=$(cad_group datasets/splits/test.txt)
smooth=$(smooth_group datasets/splits/test.txt)

if want cad; then
  "$bin" -d "$test_set" -m "$model" --mesh "$cad" --levels 0.01,0.015 \
    --title "CAD-like test meshes" --note "$(note "dfnf-compare --mesh $cad --levels 0.01,0.015")" \
    -o results/cad.md --jsonl results/raw/cad.jsonl
  written+=" results/cad.md"
fi
if want smooth; then
  "$bin" -d "$test_set" -m "$model" --mesh "$smooth" --levels 0.01,0.015 \
    --tables normals,filtered-normals,rmse,chamfer,iterations,timing \
    --title "Smooth test meshes" --note "$(note "dfnf-compare --mesh $smooth --levels 0.01,0.015")" \
    -o results/smooth.md --jsonl results/raw/smooth.jsonl
  written+=" results/smooth.md"
fi

# Virtual scans of the test meshes (ground_truth/virtual_scan.h): four viewpoints, occlusion,
# grazing samples dropped, 0.5 % range noise along the lines of sight.
if want virtual_scans; then
  scan_set=build/datasets/test_virtual_scans
  [ -f "$scan_set/manifest.tsv" ] ||
    "$build/train/dfnf-dataset" --config configs/dataset.yaml --split datasets/splits/test.txt --output "$scan_set" \
      --levels 0.005 --scan-viewpoints 4 >/dev/null
  "$bin" -d "$scan_set" -m "$model" --levels 0.005 --tables normals,filtered-normals,rmse,chamfer,timing \
    --title "Virtual scans of the test meshes" \
    --note "$(note "dfnf-dataset --scan-viewpoints 4, dfnf-compare --levels 0.005")" \
    -o results/virtual_scans.md --jsonl results/raw/virtual_scans.jsonl
  written+=" results/virtual_scans.md"
fi

# Meshes in neither split: the same tables at 1 % noise, one section per group.
if want unseen; then
  unseen_set=build/datasets/unseen_tables
  if grep -qxFf <(meshes_of datasets/splits/train.txt datasets/splits/test.txt) <(meshes_of datasets/splits/unseen.txt); then
    echo "datasets/splits/unseen.txt: a mesh is also in train.txt or test.txt" >&2; exit 1
  fi
  [ -f "$unseen_set/manifest.tsv" ] ||
    "$build/train/dfnf-dataset" --config configs/dataset.yaml --split datasets/splits/unseen.txt --output "$unseen_set" \
      --levels 0.01 >/dev/null
  unseen_cad=$(cad_group datasets/splits/unseen.txt)
  unseen_smooth=$(smooth_group datasets/splits/unseen.txt)
  "$bin" -d "$unseen_set" -m "$model" --mesh "$unseen_cad" --levels 0.01 \
    --tables normals,filtered-normals,rmse,chamfer,classification \
    --title "CAD-like meshes in neither split" --note "$(note "dfnf-compare --mesh $unseen_cad --levels 0.01")" \
    -o build/datasets/unseen_cad.md --jsonl results/raw/unseen_cad.jsonl
  "$bin" -d "$unseen_set" -m "$model" --mesh "$unseen_smooth" --levels 0.01 \
    --tables normals,filtered-normals,rmse,chamfer \
    --title "Smooth meshes in neither split" --note "$(note "dfnf-compare --mesh $unseen_smooth --levels 0.01")" \
    -o build/datasets/unseen_smooth.md --jsonl results/raw/unseen_smooth.jsonl
  { cat build/datasets/unseen_cad.md; echo; cat build/datasets/unseen_smooth.md; } > results/unseen.md.tmp
  mv results/unseen.md.tmp results/unseen.md
  written+=" results/unseen.md"
fi

if want density; then
  densities=()
  for n in 10000 50000 100000; do
    dir=build/datasets/density_$n
    [ -f "$dir/manifest.tsv" ] || { echo fandisk > build/datasets/density.txt
      "$build/train/dfnf-dataset" --config configs/dataset.yaml --split build/datasets/density.txt --output "$dir" \
        --num-points $n --levels 0.01 >/dev/null; }
    densities+=("$dir")
  done
  "$bin" -d "$(IFS=,; echo "${densities[*]}")" -m "$model" --mesh fandisk --levels 0.01 --label points \
    --filters jet-smooth,bilateral,pca+update,bf+update,pca+lu2018 --tables normals,filtered-normals,rmse,chamfer,timing \
    --title "Density: fandisk at 1 % noise" --note "$(note "dfnf-compare on 10K, 50K and 100K points; WLOP left out for time")" \
    -o results/density.md --jsonl results/raw/density.jsonl
  written+=" results/density.md"
fi

if want outliers; then
  "$bin" -d "$test_set" -m "$model" --mesh fandisk --levels 0.01 --outliers 0,0.03,0.06,0.09 --label outliers \
    --tables normals,filtered-normals,rmse,chamfer,classification \
    --title "Outliers: fandisk at 1 % noise, a share of points displaced by up to 5 % of D" \
    --note "$(note "dfnf-compare --outliers 0,0.03,0.06,0.09")" -o results/outliers.md --jsonl results/raw/outliers.jsonl
  "$bin" -d "$test_set" -m "$model" --mesh fandisk --levels 0.01 --outliers 0,0.03,0.06,0.09 --label outliers \
    --outlier-step --normals "" --filters "" --no-oracle --tables normals,filtered-normals,rmse,chamfer,classification \
    --title "Outliers, with dfnf's statistical outlier step (dfnf-infer --outliers)" \
    --note "$(note "dfnf-compare --outliers 0,0.03,0.06,0.09 --outlier-step")" -o results/outliers_step.md \
    --jsonl results/raw/outliers_step.jsonl
  written+=" results/outliers.md results/outliers_step.md"
fi
# Real scans (bench/scan_benchmark): the clean scan is its own reference; harm, then 0.5 % and
# 1 % noise against the classical filters.
if want scans; then
  scans=kitten.xyz,oni.ply,hippo1.ply,hippo2.ply,ball.ply,poste_france.xyz,radar.xyz,building.ply,point_set_3.xyz,bumpy-sphere,engraved-plate
  {
    echo "# Real scans: harm on the clean scan, and noise removed at 0.5 % and 1 %"
    echo
    echo "$(note "scan_benchmark --scans $scans --levels 0,0.005,0.01")"
    echo "RMS distance to the clean scan's surface ÷ its spacing (level 0: the harm of filtering the clean scan);"
    echo "Chamfer ×1e-5. The classical filters run as configs/baselines.yaml sets them (tuned on 20,000-point clouds), and rows marked"
    echo "[5k] or [2k] as configs/baselines-pts5000.yaml or -pts2000.yaml do, for the scans nearer to that point count"
    echo "([docs/evaluation.md](../docs/evaluation.md#real-scans))."
    echo
    "$build/bench/scan_benchmark" --scans "$scans" --levels 0,0.005,0.01 --model "$model"
  } > results/scans.md.tmp
  mv results/scans.md.tmp results/scans.md
  written+=" results/scans.md"
fi
echo "wrote$written"
