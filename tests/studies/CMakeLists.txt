cdpr_add_test_suite(studies_tests
  SOURCES
    compensated_responses_test.cpp
    correction_table_test.cpp
    evaluate_points_test.cpp
    every_cable_index_test.cpp
    graded_box_test.cpp
    calibration_fit_test.cpp
    campaign_design_test.cpp
    calibration_posterior_test.cpp
    rigid_calibration_test.cpp
    measurement_simulation_test.cpp
    model_combinations_test.cpp
    global_index_test.cpp
    path_study_test.cpp
    plan_overrides_test.cpp
    plan_property_test.cpp
    plan_test.cpp
    plane_study_test.cpp
    responses_key_test.cpp
    rigid_plan_test.cpp
    sag_study_test.cpp
    sampling_plan_test.cpp
    stage_codec_test.cpp
    volume_study_test.cpp
    workspace_study_test.cpp
  LIBS cdpr::studies cdpr::paper cdpr::app)
target_compile_definitions(studies_tests PRIVATE CDPR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
