# cmake --install: the libraries, the public headers and a CMake package, so
# that a project can use find_package(motiongen) and link motiongen::mocap,
# motiongen::dtw, motiongen::features, motiongen::discriminator (and
# motiongen::generator when built with MOTIONGEN_WITH_GENERATOR).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

foreach(target IN LISTS motiongen_installed)
  string(REPLACE "motiongen_" "" short ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${short})
endforeach()
install(TARGETS ${motiongen_installed} EXPORT motiongenTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(motiongen_header_dirs mocap retarget dtw features discriminator)
if(TARGET motiongen_generator)
  list(APPEND motiongen_header_dirs generator)
endif()
foreach(dir IN LISTS motiongen_header_dirs)
  install(DIRECTORY ${MOTIONGEN_INCLUDE_DIR}/motiongen/${dir} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/motiongen)
endforeach()

set(motiongen_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/motiongen)
install(EXPORT motiongenTargets NAMESPACE motiongen:: DESTINATION ${motiongen_cmake_dir})
set(MOTIONGEN_WITH_GENERATOR_INSTALLED ${MOTIONGEN_WITH_GENERATOR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/motiongenConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/motiongenConfig.cmake INSTALL_DESTINATION ${motiongen_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/motiongenConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/motiongenConfig.cmake ${PROJECT_BINARY_DIR}/motiongenConfigVersion.cmake
        DESTINATION ${motiongen_cmake_dir})
