cdpr_add_test_suite(paper_tests
  SOURCES
    check_test.cpp
    claims_test.cpp
    cogiro_study_test.cpp
    comparison_test.cpp
    compensation_study_test.cpp
    conventions_test.cpp
    doe_study_test.cpp
    index_benchmark_test.cpp
    paper_study_test.cpp
    redundancy_test.cpp
    robots_study_test.cpp
  LIBS cdpr::paper cdpr::app fmt::fmt)
target_compile_definitions(paper_tests PRIVATE CDPR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
