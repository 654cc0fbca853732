if(DFNF_BUILD_LEARNING)
  add_executable(dfnf-info info_main.cpp)
  target_link_libraries(dfnf-info PRIVATE dfnf_learning CLI11::CLI11)
endif()
