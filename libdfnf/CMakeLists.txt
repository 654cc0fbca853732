# Geometry layer: IO, ground truth, noise, patches and datasets. No Torch.
add_library(dfnf_geometry STATIC
  core/atomic_file.cpp
  core/canvas.cpp
  core/config_node.cpp
  core/output_path.cpp
  core/point_cloud.cpp
  core/progress_line.cpp
  core/run_main.cpp
  core/runtime.cpp
  core/sha256.cpp
  core/threads.cpp
  core/triangle_mesh.cpp
  io/pcd_format.cpp
  io/ply_format.cpp
  io/point_cloud_io.cpp
  io/read_mesh.cpp
  io/scalar_bytes.cpp
  io/text_cloud.cpp
  io/text_reader.cpp
  io/triangulate_polygon.cpp
  io/input_file.cpp
  geometry/average_spacing.cpp
  geometry/cloud_degeneracy.cpp
  geometry/kd_tree.cpp
  geometry/mesh_normals.cpp
  geometry/orient_normals.cpp
  geometry/pca_frame.cpp
  geometry/two_plane_fit.cpp
  geometry/normal_voting.cpp
  geometry/weld_vertices.cpp
  ground_truth/point_labels.cpp
  ground_truth/procedural_cad.cpp
  ground_truth/resolved_creases.cpp
  ground_truth/sample_mesh.cpp
  ground_truth/sharp_set.cpp
  noise/gaussian_noise.cpp
  noise/outliers.cpp
  patch/height_map.cpp
  render/color_map.cpp
  render/point_renderer.cpp
  patch/patch_frame_labels.cpp
  patch/resize_maps.cpp
  data/build_dataset.cpp
  data/dataset_config.cpp
  data/labeled_cloud.cpp
  data/labeled_cloud_io.cpp
  data/manifest.cpp
  data/patch_augment.cpp
  data/patch_dataset.cpp
  baselines/baseline_config.cpp
  baselines/cgal_filters.cpp
  baselines/cgal_normals.cpp
  baselines/describe_baseline.cpp
  baselines/normal_baselines.cpp
  baselines/position_baselines.cpp
  filter/position_update.cpp
  filter/statistical_outliers.cpp
  infer/inference_config.cpp
  infer/model_manifest.cpp
  metrics/evaluate_result.cpp
  metrics/normal_error.cpp
  metrics/scan_reference.cpp
  metrics/surface_distance.cpp
)
set_source_files_properties(core/run_main.cpp PROPERTIES COMPILE_DEFINITIONS DFNF_VERSION="${PROJECT_VERSION}")
target_include_directories(dfnf_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dfnf_geometry
  PUBLIC Eigen3::Eigen fmt::fmt spdlog::spdlog OpenMP::OpenMP_CXX
  PRIVATE yaml-cpp CGAL::CGAL nlohmann_json::nlohmann_json OpenSSL::Crypto ${CMAKE_DL_LIBS})
if(TARGET CGAL::TBB_support)
  target_link_libraries(dfnf_geometry PRIVATE CGAL::TBB_support)
endif()
set_target_properties(dfnf_geometry PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Learning layer: LibTorch. A precompiled <torch/torch.h> halves its build time.
if(DFNF_BUILD_LEARNING)
  add_library(dfnf_learning STATIC
    nn/lenet.cpp
    nn/losses.cpp
    nn/model.cpp
    nn/resnet_regressor.cpp
    nn/torch_runtime.cpp
    infer/model_set.cpp
    infer/point_cloud_filter.cpp
    evaluation/compare_methods.cpp
    evaluation/comparison_tables.cpp
    train/check_resume_config.cpp
    train/checkpoint.cpp
    train/distributed.cpp
    train/loss_plot.cpp
    train/progress_bar.cpp
    train/train_config.cpp
    train/trainer.cpp
  )
  target_link_libraries(dfnf_learning PUBLIC dfnf_geometry ${TORCH_LIBRARIES} PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
  target_include_directories(dfnf_learning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_precompile_headers(dfnf_learning PRIVATE <torch/torch.h>)
endif()
