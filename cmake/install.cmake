# The installed package: the MuJoCo-free layers (the controller and everything under it) as
# static libraries with their headers, a CMake config package giving the imported targets
# servowalk::<layer>, and the shipped robots under share/servowalk/robots
# (servowalk_ROBOTS_DIR). `find_package(servowalk CONFIG REQUIRED)` then
# `target_link_libraries(app PRIVATE servowalk::control)`; examples/ does so.
include(CMakePackageConfigHelpers)

set(SERVOWALK_INSTALLED_LAYERS config model qp wbc vision walking coupling control)
set(SERVOWALK_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/servowalk)

foreach(layer ${SERVOWALK_INSTALLED_LAYERS})
  # Eigen's fixed-size types change layout with the instruction set: a user's code must be
  # compiled with the libraries' flags. A native build's package is thus for the machine it
  # was built on (its users compile with -march=native there too); a package for other
  # machines is built without SERVOWALK_NATIVE. (A CPU model's name is no substitute: the
  # compiler may resolve it to a model without instructions -march=native enabled.)
  if(SERVOWALK_NATIVE)
    target_compile_options(servowalk_${layer} INTERFACE $<INSTALL_INTERFACE:-march=native>)
  endif()
  install(TARGETS servowalk_${layer} EXPORT servowalkTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/servowalk/${layer}
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/servowalk
          FILES_MATCHING PATTERN "*.hpp")
endforeach()

install(EXPORT servowalkTargets NAMESPACE servowalk:: DESTINATION ${SERVOWALK_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/servowalkConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/servowalkConfig.cmake
                              INSTALL_DESTINATION ${SERVOWALK_CMAKE_DIR}
                              PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/servowalkConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/servowalkConfig.cmake
              ${PROJECT_BINARY_DIR}/servowalkConfigVersion.cmake
        DESTINATION ${SERVOWALK_CMAKE_DIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/robots/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/servowalk/robots
        FILES_MATCHING PATTERN "*.urdf" PATTERN "*.yaml" PATTERN "*.md")
