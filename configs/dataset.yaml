# dfnf-dataset: clean samples, noisy clouds and per-point labels from meshes.
# Every key mirrors a field of dfnf::DatasetConfig (libdfnf/data/dataset_config.h); a missing
# key keeps that default, an unknown key is an error. Relative paths are from the working
# directory (run from the repository root).
dataset:
  meshes_dir: ""            # "" = $DFNF_CACHE/data/meshes (datasets/get_meshes.sh), default ~/.cache/dfnf
  split: datasets/splits/train.txt
  output: build/datasets/train
  noise_levels: [0.005, 0.01, 0.015, 0.02]   # Gaussian sigma as a fraction of the bbox diagonal
  seed: 1
  rotate: true              # a random rotation per mesh (training augmentation)
  ascii: false              # binary little-endian PLY
  threads: 0                # 0 = all cores
sampling:
  num_points: 20000         # area samples per mesh (the paper: 10K-30K)
  scan_viewpoints: 0        # > 0: a virtual scan from this many viewpoints (the visible samples;
                            # noise along the lines of sight); 0 = plain area samples
  scan_distance: 1.5        # the viewpoints' distance from the box centre, x the diagonal
  scan_max_incidence_deg: 75  # samples seen at a larger angle to their normal are dropped
ground_truth:
  sharp_angle_deg: 18       # Thuermer normal vs face normal
  crease_scale: 3.0         # creases must show over 3 x the clean spacing (0 = every mesh-level sharp edge, the paper)
  crease_min_length: 5.0    # and form feature curves at least 5 x the clean spacing long
  spacing_k: 6              # r_avg = mean distance to the k nearest neighbours
  pair_rule: across         # a feature point's n1/n2: its own face and the face across the crease
                            # within across_radius (widest = the widest pair of its patch, the paper)
  across_radius: 3.0        # x r_avg
  patch_radius: 5.0         # x r_avg, the patch for the priorities (and for widest pairs)
  feature_band: 2.0         # r_f, x r_avg
  sigma_f: 2.0              # x r_avg
  balance_threshold: 0.06   # |w1-w2|/(w1+w2) below this is a balance point
procedural:                 # shapes drawn by libdfnf/ground_truth/procedural_cad.h and procedural_smooth.h
  count: 0                  # CAD-like; none here: scripts/train_default.sh adds them with --procedural
  smooth_count: 0           # smooth with thin parts; scripts/train_default.sh adds them with --procedural-smooth
  seed: 1
  levels_per_shape: 2       # noise levels per shape, drawn from noise_levels (0 = all)
