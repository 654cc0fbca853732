find_package(Catch2 2 REQUIRED)
include(Catch)

# Geometry-layer tests: no Torch, so they build and start fast.
add_executable(dfnf_geometry_tests
  test_main.cpp
  fixtures.cpp
  core/config_node_test.cpp
  core/atomic_file_test.cpp
  core/output_path_test.cpp
  core/sha256_test.cpp
  core/progress_line_test.cpp
  core/run_main_test.cpp
  core/exact_sum_test.cpp
  core/global_quantile_test.cpp
  io/pcd_format_test.cpp
  io/point_cloud_io_test.cpp
  io/text_cloud_test.cpp
  io/read_mesh_test.cpp
  io/input_file_test.cpp
  io/model_manifest_test.cpp
  io/triangulate_polygon_test.cpp
  io/fuzz_regressions_test.cpp
  io/bad_input_matrix_test.cpp
  geometry/average_spacing_test.cpp
  geometry/cloud_degeneracy_test.cpp
  geometry/pca_frame_test.cpp
  geometry/surface_noise_test.cpp
  geometry/two_plane_fit_test.cpp
  geometry/normal_voting_test.cpp
  geometry/orient_normals_test.cpp
  geometry/kd_tree_test.cpp
  geometry/spatial_tiles_test.cpp
  render/canvas_test.cpp
  render/point_renderer_test.cpp
  baselines/baselines_test.cpp
  baselines/baseline_config_test.cpp
  ground_truth/sample_mesh_test.cpp
  ground_truth/sharp_set_test.cpp
  ground_truth/resolved_creases_test.cpp
  ground_truth/point_labels_test.cpp
  ground_truth/procedural_cad_test.cpp
  ground_truth/procedural_smooth_test.cpp
  ground_truth/relief_shapes_test.cpp
  ground_truth/virtual_scan_test.cpp
  noise/gaussian_noise_test.cpp
  noise/outliers_test.cpp
  patch/height_map_test.cpp
  patch/resize_maps_test.cpp
  patch/patch_frame_labels_test.cpp
  data/build_dataset_test.cpp
  data/patch_augment_test.cpp
  data/patch_dataset_test.cpp
  filter/position_update_test.cpp
  filter/statistical_outliers_test.cpp
  metrics/metrics_test.cpp
  metrics/scan_reference_test.cpp
  render/render_cli_test.cpp
)
target_include_directories(dfnf_geometry_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dfnf_geometry_tests PRIVATE dfnf_evaluation Catch2::Catch2 nlohmann_json::nlohmann_json)
target_compile_definitions(dfnf_geometry_tests PRIVATE DFNF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DFNF_DATASET_BINARY="$<TARGET_FILE:dfnf-dataset>" DFNF_RENDER_BINARY="$<TARGET_FILE:dfnf-render>")
add_dependencies(dfnf_geometry_tests dfnf-dataset dfnf-render)
catch_discover_tests(dfnf_geometry_tests)

if(DFNF_BUILD_LEARNING)
  add_executable(dfnf_distributed_helper train/distributed_helper.cpp)
  target_include_directories(dfnf_distributed_helper PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(dfnf_distributed_helper PRIVATE dfnf_learning)
  target_compile_definitions(dfnf_distributed_helper PRIVATE DFNF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_precompile_headers(dfnf_distributed_helper REUSE_FROM dfnf_learning)

  add_executable(dfnf_learning_tests
    test_main.cpp
    fixtures.cpp
    nn/torch_runtime_test.cpp
    nn/losses_test.cpp
    nn/model_test.cpp
    nn/train_config_test.cpp
    train/check_resume_config_test.cpp
    train/trainer_test.cpp
    train/distributed_test.cpp
    train/kill_resume_test.cpp
    train/train_main_test.cpp
    infer/inference_config_test.cpp
    infer/inference_options_test.cpp
    infer/infer_main_test.cpp
    infer/model_set_test.cpp
    infer/pass_stages_test.cpp
    infer/point_cloud_filter_test.cpp
    infer/tiled_filter_test.cpp
    comparison/compare_methods_test.cpp
  )
  target_include_directories(dfnf_learning_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/infer)
  target_link_libraries(dfnf_learning_tests PRIVATE dfnf_learning Catch2::Catch2 nlohmann_json::nlohmann_json CLI11::CLI11)
  target_compile_definitions(dfnf_learning_tests PRIVATE DFNF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DFNF_DISTRIBUTED_HELPER="$<TARGET_FILE:dfnf_distributed_helper>" DFNF_TRAIN_BINARY="$<TARGET_FILE:dfnf-train>"
    DFNF_INFER_BINARY="$<TARGET_FILE:dfnf-infer>")
  target_precompile_headers(dfnf_learning_tests REUSE_FROM dfnf_learning)
  add_dependencies(dfnf_learning_tests dfnf_distributed_helper dfnf-train dfnf-infer)
  catch_discover_tests(dfnf_learning_tests)
endif()

# A program outside the tree builds against the installed CMake package and runs.
add_test(NAME test_cmake_package COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/package/consumer_test.sh" "${PROJECT_BINARY_DIR}")

# No layer of libdfnf/ includes one above it (README.md, "Layout").
add_test(NAME test_layers COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/check_layers.sh")

# ctest passes a discovered test's name to Catch as a filter, and a name holding ';' becomes
# a filter that matches nothing, so that test would pass without running: forbid such names.
add_test(NAME test_names_hold_no_semicolon
  COMMAND sh -c "! grep -rnE 'TEST_CASE\\(\"[^\"]*;' '${CMAKE_CURRENT_SOURCE_DIR}'")
