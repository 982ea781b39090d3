cdpr_add_test_suite(core_tests
  SOURCES
    all_cable_test.cpp
    property_test.cpp
    cable_geometry_test.cpp
    pulley_test.cpp
    degm_solver_test.cpp
    conventions_test.cpp
    derivatives_test.cpp
    column_search_test.cpp
    largest_box_test.cpp
    model_serialisation_test.cpp
    reference_model_test.cpp
    reference_table_test.cpp
    rigid_reference_test.cpp
    robot_validation_test.cpp
    standard_model_test.cpp
  LIBS cdpr::core fmt::fmt nlohmann_json::nlohmann_json)
