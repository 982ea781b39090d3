cdpr_add_test_suite(engine_tests
  SOURCES
    chunked_evaluation_test.cpp
    run_timing_test.cpp
    stage_cache_test.cpp
    checkpoint_test.cpp
  LIBS cdpr::engine)
