# Benchmarks: speed and memory targets live here, not in timed unit tests.
foreach(name height_map_throughput height_map_memory balance_study)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE dfnf_geometry CLI11::CLI11)
endforeach()
