add_executable(dfnf-dataset build_dataset_main.cpp)
target_link_libraries(dfnf-dataset PRIVATE dfnf_geometry CLI11::CLI11)
