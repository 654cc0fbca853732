# The layers, each a target that links only the ones below it (README.md, "Layout"):
#   dfnf_core        core, io, geometry, filter, noise, patch   (no Torch)
#   dfnf_data        ground_truth, data                          (no Torch)
#   dfnf_evaluation  metrics, baselines, render                  (no Torch)
#   dfnf_learning    nn, train, infer, comparison                (LibTorch)
add_library(dfnf_core STATIC
  core/atomic_file.cpp
  core/config_node.cpp
  core/exact_sum.cpp
  core/global_quantile.cpp
  core/output_path.cpp
  core/point_cloud.cpp
  core/progress_line.cpp
  core/run_main.cpp
  core/runtime.cpp
  core/sha256.cpp
  core/threads.cpp
  core/triangle_mesh.cpp
  io/input_file.cpp
  io/model_manifest.cpp
  io/pcd_format.cpp
  io/ply_format.cpp
  io/point_cloud_io.cpp
  io/read_mesh.cpp
  io/scalar_bytes.cpp
  io/text_cloud.cpp
  io/text_reader.cpp
  io/triangulate_polygon.cpp
  geometry/average_spacing.cpp
  geometry/cloud_degeneracy.cpp
  geometry/kd_tree.cpp
  geometry/mesh_normals.cpp
  geometry/normal_voting.cpp
  geometry/orient_normals.cpp
  geometry/spatial_tiles.cpp
  geometry/pca_frame.cpp
  geometry/surface_noise.cpp
  geometry/two_plane_fit.cpp
  geometry/weld_vertices.cpp
  filter/position_update.cpp
  filter/statistical_outliers.cpp
  noise/gaussian_noise.cpp
  noise/outliers.cpp
  patch/height_map.cpp
  patch/patch_frame_labels.cpp
  patch/resize_maps.cpp
)
set_source_files_properties(core/run_main.cpp PROPERTIES COMPILE_DEFINITIONS DFNF_VERSION="${PROJECT_VERSION}")
target_include_directories(dfnf_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/dfnf>)
target_link_libraries(dfnf_core
  PUBLIC Eigen3::Eigen fmt::fmt spdlog::spdlog OpenMP::OpenMP_CXX
  PRIVATE yaml-cpp CGAL::CGAL nlohmann_json::nlohmann_json OpenSSL::Crypto ${CMAKE_DL_LIBS})

add_library(dfnf_data STATIC
  ground_truth/point_labels.cpp
  ground_truth/procedural_cad.cpp
  ground_truth/procedural_smooth.cpp
  ground_truth/relief_shapes.cpp
  ground_truth/resolved_creases.cpp
  ground_truth/sample_mesh.cpp
  ground_truth/sharp_set.cpp
  ground_truth/solid_mesh.cpp
  ground_truth/virtual_scan.cpp
  data/build_dataset.cpp
  data/dataset_config.cpp
  data/labeled_cloud.cpp
  data/labeled_cloud_io.cpp
  data/manifest.cpp
  data/patch_augment.cpp
  data/patch_dataset.cpp
)
target_link_libraries(dfnf_data PUBLIC dfnf_core PRIVATE yaml-cpp CGAL::CGAL)

add_library(dfnf_evaluation STATIC
  metrics/evaluate_result.cpp
  metrics/normal_error.cpp
  metrics/scan_reference.cpp
  metrics/surface_distance.cpp
  baselines/baseline_config.cpp
  baselines/cgal_filters.cpp
  baselines/cgal_normals.cpp
  baselines/describe_baseline.cpp
  baselines/normal_baselines.cpp
  baselines/position_baselines.cpp
  render/canvas.cpp
  render/font.cpp
  render/color_map.cpp
  render/point_renderer.cpp
)
target_link_libraries(dfnf_evaluation PUBLIC dfnf_data PRIVATE yaml-cpp CGAL::CGAL nlohmann_json::nlohmann_json Freetype::Freetype)

foreach(layer dfnf_core dfnf_data dfnf_evaluation)
  if(TARGET CGAL::TBB_support)
    target_link_libraries(${layer} PRIVATE CGAL::TBB_support)
  endif()
  set_target_properties(${layer} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endforeach()

# Learning layer: LibTorch. A precompiled <torch/torch.h> halves its build time.
if(DFNF_BUILD_LEARNING)
  add_library(dfnf_learning STATIC
    nn/checkpoint.cpp
    nn/lenet.cpp
    nn/losses.cpp
    nn/model.cpp
    nn/resnet_regressor.cpp
    nn/torch_runtime.cpp
    nn/train_config.cpp
    train/check_resume_config.cpp
    train/distributed.cpp
    train/loss_plot.cpp
    train/progress_bar.cpp
    train/trainer.cpp
    infer/inference_config.cpp
    infer/model_set.cpp
    infer/pass_stages.cpp
    infer/point_cloud_filter.cpp
    infer/tile_store.cpp
    infer/tiled_filter.cpp
    comparison/compare_methods.cpp
    comparison/comparison_tables.cpp
  )
  target_link_libraries(dfnf_learning PUBLIC dfnf_evaluation ${TORCH_LIBRARIES} PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
  target_precompile_headers(dfnf_learning PRIVATE <torch/torch.h>)
endif()
