# Benchmarks: speed and memory targets live here, not in timed unit tests.
foreach(name height_map_throughput height_map_memory)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE dfnf_evaluation CLI11::CLI11)
endforeach()

if(DFNF_BUILD_LEARNING)
  add_executable(network_throughput network_throughput.cpp)
  target_link_libraries(network_throughput PRIVATE dfnf_learning CLI11::CLI11)
  target_precompile_headers(network_throughput REUSE_FROM dfnf_learning)

  add_executable(scan_benchmark scan_benchmark.cpp)
  target_link_libraries(scan_benchmark PRIVATE dfnf_learning CLI11::CLI11)
  target_precompile_headers(scan_benchmark REUSE_FROM dfnf_learning)

  add_executable(large_cloud large_cloud.cpp)
  target_link_libraries(large_cloud PRIVATE dfnf_learning CLI11::CLI11)
  target_precompile_headers(large_cloud REUSE_FROM dfnf_learning)
endif()
