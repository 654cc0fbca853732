# install(): the layer libraries with their headers, the command-line tools, the shipped models
# and configs, and the CMake package (cmake/dfnfConfig.cmake.in) under lib/cmake/dfnf.
#   cmake --install build --prefix /opt/dfnf
#   find_package(dfnf REQUIRED)  target_link_libraries(app PRIVATE dfnf::core)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(dfnf_layers dfnf_core dfnf_data dfnf_evaluation)
if(DFNF_BUILD_LEARNING)
  list(APPEND dfnf_layers dfnf_learning)
endif()
foreach(layer ${dfnf_layers})
  string(REPLACE "dfnf_" "" short ${layer})
  set_target_properties(${layer} PROPERTIES EXPORT_NAME ${short})
endforeach()
install(TARGETS ${dfnf_layers} EXPORT dfnfTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/dfnf)
install(DIRECTORY libdfnf/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/dfnf FILES_MATCHING PATTERN "*.h")
install(EXPORT dfnfTargets NAMESPACE dfnf:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dfnf)
configure_package_config_file(cmake/dfnfConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/dfnfConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dfnf)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/dfnfConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/dfnfConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/dfnfConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dfnf)

set(dfnf_tools dfnf-render dfnf-eval dfnf-dataset)
if(DFNF_BUILD_LEARNING)
  list(APPEND dfnf_tools dfnf-infer dfnf-compare dfnf-info dfnf-train)
endif()
install(TARGETS ${dfnf_tools} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# dfnf-infer finds BIN/../share/dfnf/models/default (infer/model_set.h, default_model_folder).
install(DIRECTORY models/default DESTINATION ${CMAKE_INSTALL_DATADIR}/dfnf/models)
install(DIRECTORY configs DESTINATION ${CMAKE_INSTALL_DATADIR}/dfnf)
