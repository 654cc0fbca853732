# dfnf-infer's parameters: `dfnf-infer --config configs/infer.yaml ...`. Every key mirrors a
# field of dfnf::InferenceParams (libdfnf/infer/inference_params.h) and holds its default
# (a test checks that the two agree); a missing key keeps the default, an unknown key is an
# error. Command-line options override the file.
inference:
  feature_threshold: 0      # ϖ_t; 0 = the threshold stored with the classifier, 1 or more = no features
  iterations: 6             # κ, filtering passes (with adaptive: the most of them)
  move_points: true         # false: normals only
  adaptive: true            # measure the noise σ̂ first; cap moves and stop early by it
  max_shift: 6.0            # × σ̂, the farthest a point may move in all
  stop_shift: 0.25          # × σ̂, a pass that moves points less (RMS) ends filtering
  total_shift: 1.0          # × σ̂, the RMS distance from the input that ends filtering; 0 = none
  full_update_noise: 0      # × r_avg: below this σ̂ the update takes fewer than update.k neighbours; 0 = never
  perturb: true             # the paper's perturbation of feature points' map centres
  batch_size: 1024          # maps per network call
  vote: true                # plane voting over every point
  hedge: true               # report the hedged normals (false: the sharp ones)
  no_rival_fallback: true   # with voting: the non-feature net's normal where no second face is near
  threads: 0                # 0 = all cores
spacing:
  k: 6                      # r_avg: mean distance to the k nearest neighbours
  band: 4.0                 # ... over the points whose own spacing is within this factor of the median
voting:
  radius: 2.0               # R_v, × r_avg
  fit_radius: 5.0           # R_f, × r_avg
  fit_normal_sigma: 0.7
  fit_iterations: 3
  min_fit_weight: 3.0       # a refit whose supporters weigh less keeps the candidate's normal
  rival_angle: 30.0         # degrees: candidates this far from the winner are another face
  normal_sigma: 0.35
  tolerance_scale: 3.5      # τ = this × σ̂
  min_tolerance: 0.2        # × r_avg
  edge_scale: 0.4
  stray_scale: 2.0
  credible_rival: 0.5
  second_face: 0.7
  exact_noise: 0.01         # × r_avg
update:
  k: 20                     # neighbours of the Lu 2018 position update
  iterations: 10            # updates per pass
  normal_sigma: 0.35        # σ_n of the normal weight; 0 = unweighted
  sheet_scale: 2.0          # σ_d = max(this × σ̂, min_sheet × ρ); 0 = no sheet weight
  min_sheet: 0.1
