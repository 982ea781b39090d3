cdpr_add_test_suite(app_tests
  SOURCES
    cli_test.cpp
    study_options_test.cpp
  LIBS cdpr::app)
