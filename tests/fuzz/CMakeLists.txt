# Fuzzing cdpr's inputs (docs/reliability.md). The targets are plain functions
# (fuzz_targets.cpp): the test suite replays them over the seed corpus and every past crash;
# with CDPR_FUZZ (clang) each is also a libFuzzer executable, fuzz_<target>.
set(cdpr_fuzz_libs cdpr::studies cdpr::engine cdpr::core)
if(BUILD_TESTING AND COMMAND cdpr_add_test_suite)
  cdpr_add_test_suite(fuzz_tests
    SOURCES fuzz_replay_test.cpp fuzz_targets.cpp
    LIBS ${cdpr_fuzz_libs})
  target_compile_definitions(fuzz_tests PRIVATE CDPR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
if(CDPR_FUZZ)
  foreach(target robot_file plan_file checkpoint_file stage_file numbers caspr_file)
    add_executable(fuzz_${target} libfuzzer_main.cpp fuzz_targets.cpp)
    target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR})
    target_compile_definitions(fuzz_${target} PRIVATE CDPR_FUZZ_TARGET=${target})
    target_link_libraries(fuzz_${target} PRIVATE ${cdpr_fuzz_libs})
    # The harness is covered too; the libraries only in the files that read inputs (CMakeLists.txt).
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer-no-link)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
