include(Catch)

# One Catch2 executable per library folder; every TEST_CASE becomes a CTest test.
# cdpr_add_test_suite(NAME SOURCES ... LIBS ...)
function(cdpr_add_test_suite name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${PROJECT_SOURCE_DIR}/tests/catch_main.cpp ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE Catch2::Catch2 cdpr_warnings ${ARG_LIBS})
  # The slowest tests take a smaller resolution under the sanitizers (tests/sanitized.hpp).
  if(CDPR_SANITIZED)
    target_compile_definitions(${name} PRIVATE CDPR_SANITIZED=1)
  endif()
  # -w NoTests: a test that runs no test case fails (a name CTest splits, at a ';', matches none).
  catch_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_BINARY_DIR} EXTRA_ARGS -w NoTests)
endfunction()

foreach(folder core doe sensitivity engine studies paper app fuzz package)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()

# The rooms of the code base include only what they may (docs/architecture.md).
add_test(NAME layout_rooms COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_layout.sh)
# Every shell example of the docs marked runnable runs (not under the sanitizers: they take
# the Release executable's time).
if(NOT CDPR_SANITIZED)
  add_test(NAME docs_examples COMMAND ${PROJECT_SOURCE_DIR}/scripts/run_doc_examples.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs_examples PROPERTIES TIMEOUT 600)
endif()
# The pages of `cdpr view` and report.html in headless Chromium (docs/view.md): no console
# error, a line per cable and a marker per pulley, a picked node showing its CSV row, a
# screenshot that is not blank; for the paper's report and CoGiRo's. Debian's python3 for its
# matplotlib; skipped (77) without chromium.
if(NOT CDPR_SANITIZED)
  add_test(NAME browser_pages COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/browser_check.py $<TARGET_FILE:cdpr>)
  set_tests_properties(browser_pages PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
endif()
# The rooms of core/ stand in one order: no include runs upward.
add_test(NAME layout_core_rooms COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_core_rooms.sh)
# Only the writers, codecs, keys and file formats use nlohmann-json.
add_test(NAME layout_json_edges COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_json_edges.sh)
# No switch hides an enumerator behind a default:, and no function runs over 60 lines.
add_test(NAME layout_switches COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_switches.sh)
add_test(NAME layout_function_length
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check_function_length.py core doe sensitivity engine studies paper app python
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
