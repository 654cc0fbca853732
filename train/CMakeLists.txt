add_executable(dfnf-dataset build_dataset_main.cpp)
target_link_libraries(dfnf-dataset PRIVATE dfnf_data CLI11::CLI11)

if(DFNF_BUILD_LEARNING)
  add_executable(dfnf-train train_main.cpp)
  target_link_libraries(dfnf-train PRIVATE dfnf_learning CLI11::CLI11)
  target_precompile_headers(dfnf-train REUSE_FROM dfnf_learning)
endif()
