if(DFNF_BUILD_LEARNING)
  add_executable(dfnf-info info_main.cpp)
  target_link_libraries(dfnf-info PRIVATE dfnf_learning CLI11::CLI11)

  add_executable(dfnf-infer infer_main.cpp)
  target_link_libraries(dfnf-infer PRIVATE dfnf_learning CLI11::CLI11)
  target_precompile_headers(dfnf-infer REUSE_FROM dfnf_learning)

  add_executable(dfnf-compare compare_main.cpp)
  target_link_libraries(dfnf-compare PRIVATE dfnf_learning CLI11::CLI11)
endif()

add_executable(dfnf-render render_main.cpp)
target_link_libraries(dfnf-render PRIVATE dfnf_evaluation CLI11::CLI11)

add_executable(dfnf-eval eval_main.cpp)
target_link_libraries(dfnf-eval PRIVATE dfnf_evaluation CLI11::CLI11)
