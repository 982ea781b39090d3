# The Python package `cdpr` (pybind11, NumPy): build/python/cdpr/ holds all of it, the
# extension _cdpr and an __init__.py that names the interpreter the extension was built for
# when another one imports it. Importable from the build tree with PYTHONPATH=build/python,
# installed by `cmake --install` into lib/python3/dist-packages/cdpr (Debian's folder for
# packaged modules: on /usr/bin/python3's path when the prefix is /usr, as in the .deb).
set(cdpr_python_package ${PROJECT_BINARY_DIR}/python/cdpr)
set(cdpr_python_site lib/python3/dist-packages)
pybind11_add_module(cdpr_python MODULE module.cpp parameter_bindings.cpp robot_bindings.cpp evaluate_bindings.cpp plan_bindings.cpp calibration_bindings.cpp)
set_target_properties(cdpr_python PROPERTIES OUTPUT_NAME _cdpr LIBRARY_OUTPUT_DIRECTORY ${cdpr_python_package})
target_include_directories(cdpr_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(cdpr_python PRIVATE cdpr::studies cdpr::engine cdpr::core fmt::fmt cdpr_warnings)
configure_file(cdpr/__init__.py.in ${cdpr_python_package}/__init__.py @ONLY)
install(TARGETS cdpr_python LIBRARY DESTINATION ${cdpr_python_site}/cdpr)
install(FILES ${cdpr_python_package}/__init__.py DESTINATION ${cdpr_python_site}/cdpr)

if(BUILD_TESTING)
  # pytest, without writing a cache or bytecode into the source tree.
  add_test(NAME python_tests
           COMMAND ${Python3_EXECUTABLE} -B -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_tests PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;CDPR=$<TARGET_FILE:cdpr>;CDPR_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT 600 LABELS python)
endif()
