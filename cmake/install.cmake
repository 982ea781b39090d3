# `cmake --install build --prefix P`: the libraries and their headers (under include/cdpr/,
# included as <cdpr/core/robot/robot.hpp>), the CMake package (lib/cmake/cdpr), the cdpr
# executable, the plans and the docs; and `cpack -G DEB` from the same rules.
include(CMakePackageConfigHelpers)

set(cdpr_library_folders core engine doe sensitivity studies)
foreach(folder IN LISTS cdpr_library_folders)
  set_target_properties(cdpr_${folder} PROPERTIES EXPORT_NAME ${folder})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${folder}/ DESTINATION include/cdpr/${folder}
          FILES_MATCHING PATTERN "*.hpp" PATTERN examples EXCLUDE)
  list(APPEND cdpr_library_targets cdpr_${folder})
endforeach()
# include/cdpr: the headers include each other as "core/robot/robot.hpp"; include: users write
# <cdpr/core/robot/robot.hpp>.
install(TARGETS ${cdpr_library_targets} EXPORT cdprTargets
        ARCHIVE DESTINATION lib
        INCLUDES DESTINATION include/cdpr include)
install(EXPORT cdprTargets NAMESPACE cdpr:: DESTINATION lib/cmake/cdpr)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/cdprConfig.cmake.in ${PROJECT_BINARY_DIR}/cdprConfig.cmake
                              INSTALL_DESTINATION lib/cmake/cdpr)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cdprConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cdprConfig.cmake ${PROJECT_BINARY_DIR}/cdprConfigVersion.cmake
        DESTINATION lib/cmake/cdpr)

install(TARGETS cdpr RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/plans/ DESTINATION share/cdpr/plans)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION share/doc/cdpr)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION share/doc/cdpr)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION share/doc/cdpr/examples)

# The Debian package: its dependencies are the shared libraries the executable and the
# Python module link, as dpkg-shlibdeps finds them (Debian 12's runtime packages).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME cdpr)
set(CPACK_PACKAGE_VENDOR "cdpr")
set(CPACK_PACKAGE_CONTACT "cdpr developers <cdpr@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "pose errors of cable-driven parallel robots with pulleys and elastic cables: models, designed experiments, sensitivity")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
include(CPack)
