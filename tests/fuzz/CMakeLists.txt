# libFuzzer harnesses for every reader (clang only; scripts/fuzz.sh). The readers are compiled
# again here, instrumented, without the rest of the library.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DFNF_BUILD_FUZZ needs clang: CXX=clang++ cmake -DDFNF_BUILD_FUZZ=ON ...")
endif()
set(DFNF_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
add_library(dfnf_readers_fuzz STATIC
  ${PROJECT_SOURCE_DIR}/libdfnf/core/atomic_file.cpp
  ${PROJECT_SOURCE_DIR}/libdfnf/core/config_node.cpp
  ${PROJECT_SOURCE_DIR}/libdfnf/core/point_cloud.cpp
  ${PROJECT_SOURCE_DIR}/libdfnf/core/sha256.cpp
  ${PROJECT_SOURCE_DIR}/libdfnf/core/threads.cpp
  ${PROJECT_SOURCE_DIR}/libdfnf/core/triangle_mesh.cpp
  ${PROJECT_SOURCE_DIR}/libdfnf/geometry/kd_tree.cpp
  ${PROJECT_SOURCE_DIR}/libdfnf/ground_truth/point_labels.cpp
  ${PROJECT_SOURCE_DIR}/libdfnf/io/input_file.cpp
  ${PROJECT_SOURCE_DIR}/libdfnf/io/pcd_format.cpp
  ${PROJECT_SOURCE_DIR}/libdfnf/io/ply_format.cpp
  ${PROJECT_SOURCE_DIR}/libdfnf/io/point_cloud_io.cpp
  ${PROJECT_SOURCE_DIR}/libdfnf/io/read_mesh.cpp
  ${PROJECT_SOURCE_DIR}/libdfnf/io/scalar_bytes.cpp
  ${PROJECT_SOURCE_DIR}/libdfnf/io/text_cloud.cpp
  ${PROJECT_SOURCE_DIR}/libdfnf/io/text_reader.cpp
  ${PROJECT_SOURCE_DIR}/libdfnf/io/triangulate_polygon.cpp
  ${PROJECT_SOURCE_DIR}/libdfnf/data/dataset_config.cpp
  ${PROJECT_SOURCE_DIR}/libdfnf/io/model_manifest.cpp)
target_include_directories(dfnf_readers_fuzz PUBLIC ${PROJECT_SOURCE_DIR}/libdfnf)
target_compile_options(dfnf_readers_fuzz PRIVATE ${DFNF_FUZZ_FLAGS})
target_link_libraries(dfnf_readers_fuzz PUBLIC Eigen3::Eigen fmt::fmt yaml-cpp nlohmann_json::nlohmann_json OpenSSL::Crypto
  OpenMP::OpenMP_CXX)
foreach(target xyz pts csv pcd ply off obj yaml manifest)
  add_executable(fuzz_${target} fuzz_reader.cpp)
  target_compile_definitions(fuzz_${target} PRIVATE DFNF_FUZZ_TARGET=${target})
  target_compile_options(fuzz_${target} PRIVATE ${DFNF_FUZZ_FLAGS})
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${target} PRIVATE dfnf_readers_fuzz)
endforeach()
