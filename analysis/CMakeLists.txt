# Accuracy analyses: programs that explain where the error comes from (labels, edges, the
# noise estimate, the validation meshes). Built with the benchmarks (DFNF_BUILD_BENCH).
foreach(name balance_study msae_by_edge_distance pair_labels noise_estimate)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE dfnf_evaluation CLI11::CLI11)
endforeach()

if(DFNF_BUILD_LEARNING)
  add_executable(validation_breakdown validation_breakdown.cpp)
  target_link_libraries(validation_breakdown PRIVATE dfnf_learning CLI11::CLI11)
  target_precompile_headers(validation_breakdown REUSE_FROM dfnf_learning)
endif()
