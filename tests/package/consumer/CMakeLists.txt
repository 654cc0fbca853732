# A program outside the tree that uses an installed dfnf through its CMake package, as a C++
# user would (tests/package/consumer_test.sh builds and runs it).
cmake_minimum_required(VERSION 3.18)
project(dfnf_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(dfnf REQUIRED)
add_executable(cloud_noise cloud_noise.cpp)
target_link_libraries(cloud_noise PRIVATE dfnf::core)
