# The installed package and the Debian package, as a user gets them (docs/cpp.md, "Using
# cdpr from your own project"). Not in sanitized builds: a consumer would need the
# sanitizer's runtime to link against those libraries.
if(NOT CDPR_SANITIZED)
  add_test(NAME package_consumer
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(package_consumer PROPERTIES TIMEOUT 900 LABELS package)
  # Needs dpkg-dev (dpkg-shlibdeps), which scripts/bootstrap.sh installs.
  add_test(NAME package_deb COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh ${PROJECT_BINARY_DIR} ${CDPR_WITH_PYTHON})
  set_tests_properties(package_deb PROPERTIES TIMEOUT 900 LABELS package)
endif()
