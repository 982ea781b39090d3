cdpr_add_test_suite(studies_tests
  SOURCES
    cli_test.cpp
    conclusion_checks_test.cpp
    doe_study_test.cpp
    engine_test.cpp
    paper_study_test.cpp
    section3_test.cpp
  LIBS cdpr::studies)
