# dfnf-compare --baselines: every classical method's parameters, one line per method.
# Every key mirrors a field of dfnf::BaselineConfig (libdfnf/baselines/baseline_config.h: its
# NormalBaselineParams and PositionBaselineParams); a missing key keeps that default, an unknown
# key is an error. Radii are multiples of r_avg, the cloud's mean neighbour spacing; k are
# neighbour counts. scripts/tune_baselines.sh writes the values it chose on training meshes
# (docs/baselines.md; the grid is in docs/tuning/baselines.md).
normals:   # single shot, on the noisy input
  # Hoppe 1992: a plane fitted to the k nearest neighbours
  pca: {k: 100}
  # CGAL jet_estimate_normals
  jet: {k: 100, degree: 2}
  # CGAL vcm_estimate_normals: offset radius R, convolution radius r
  vcm: {offset_radius: 5, convolution_radius: 3}
  # bilateral normal smoothing (Huang 2013) over the ball of `radius`, from PCA normals
  bf: {radius: 5, sigma_deg: 20, iterations: 5, initial: {k: 100}}
filters:
  # CGAL jet_smooth_point_set
  jet-smooth: {k: 50, degree: 2}
  # CGAL bilateral_smooth_point_set, from PCA normals; one iteration is one CGAL call
  bilateral: {k: 30, sharpness_deg: 25, iterations: 3, initial: {k: 100}}
  # CGAL wlop_simplify_and_regularize_point_set, every point kept
  wlop: {radius: 3.5, iterations: 20}
  # rounds (kappa) x: PCA normals, then dfnf's weighted position update
  pca+update: {rounds: 1, normals: {k: 100}, update: {k: 20, iterations: 10, normal_sigma: 0.5, sheet_scale: 2, min_sheet: 0.1}}
  # the same with bilateral normals
  bf+update: {rounds: 2, normals: {radius: 5, sigma_deg: 20, iterations: 5, initial: {k: 100}}, update: {k: 20, iterations: 10, normal_sigma: 0.5, sheet_scale: 2, min_sheet: 0.1}}
  # Lu et al. 2018: rounds x: PCA normals, then the plain update (no normal or sheet weights)
  pca+lu2018: {rounds: 1, normals: {k: 100}, update: {k: 10, iterations: 10}}
