# bench/scan_benchmark's classical filters for clouds of about 2,000 points, chosen by
# `DFNF_BUILD_DIR=build DFNF_THREADS=2 DFNF_POINTS=2000 scripts/tune_baselines.sh`
# on training meshes with 2,000 area samples each, at 0.5 % and 1 % noise (docs/tuning/baselines-pts2000.md).
# Keys as in configs/baselines.yaml; with no normals section the estimators keep their struct defaults.
filters:
  jet-smooth: {k: 15, degree: 2}
  bilateral: {k: 20, sharpness_deg: 25, iterations: 1, initial: {k: 30}}
  pca+update: {rounds: 1, normals: {k: 15}, update: {k: 7, iterations: 10, normal_sigma: 0.5, sheet_scale: 2, min_sheet: 0.1}}
  pca+lu2018: {rounds: 1, normals: {k: 10}, update: {k: 5, iterations: 10}}
