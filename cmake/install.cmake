# `cmake --install build --component engine` installs the engine (its static libraries, its
# headers under include/riemlab/engine/, and a CMake package) so that another project writes
#   find_package(riemlab REQUIRED)
#   target_link_libraries(my_robot PRIVATE riemlab::engine)
# (docs/embedding.md; tests/build/test_install.sh builds that example against it).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(riemlab_install_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/riemlab)
set_target_properties(riemlab_engine PROPERTIES EXPORT_NAME engine)
set_target_properties(riemlab_files PROPERTIES EXPORT_NAME files)
set_target_properties(riemlab_warnings PROPERTIES EXPORT_NAME warnings)
# The libraries' include directory is the source tree when building and include/riemlab once
# installed: headers include each other as "engine/...".
foreach(target riemlab_engine riemlab_files)
  get_target_property(dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
  set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES
    "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>;$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/riemlab>")
endforeach()
install(TARGETS riemlab_engine riemlab_files riemlab_warnings EXPORT riemlabTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT engine)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/engine/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/riemlab/engine
        COMPONENT engine FILES_MATCHING PATTERN "*.hpp")
install(EXPORT riemlabTargets NAMESPACE riemlab:: DESTINATION ${riemlab_install_cmake_dir}
        COMPONENT engine)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/riemlabConfig.cmake.in
  ${PROJECT_BINARY_DIR}/riemlabConfig.cmake INSTALL_DESTINATION ${riemlab_install_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/riemlabConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/riemlabConfig.cmake ${PROJECT_BINARY_DIR}/riemlabConfigVersion.cmake
        DESTINATION ${riemlab_install_cmake_dir} COMPONENT engine)
