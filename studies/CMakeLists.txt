# Reusable studies on robots: the engine applied to desired poses, paths, planes, volumes,
# workspaces and RW_max, robot experiments and the global index; typed results, and their
# writers (CSV, summary.json, gnuplot) at the edges. Knows nothing of the paper or of CLI11.
# The scripts `cdpr view` inlines in its page (docs/view.md), embedded at build time: three.js
# and its orbit controls from Debian's libjs-three, and the page's own script.
set(CDPR_THREE_JS /usr/share/javascript/three/build/three.min.js CACHE FILEPATH "three.js (Debian: libjs-three)")
set(CDPR_ORBIT_CONTROLS_JS /usr/share/javascript/three/examples/js/controls/OrbitControls.js
    CACHE FILEPATH "three.js's OrbitControls, the non-module build (Debian: libjs-three)")
foreach(asset IN ITEMS "three_js|${CDPR_THREE_JS}" "orbit_controls_js|${CDPR_ORBIT_CONTROLS_JS}"
                       "robot_view_js|${CMAKE_CURRENT_SOURCE_DIR}/output/robot_view.js")
  string(REPLACE "|" ";" parts "${asset}")
  list(GET parts 0 name)
  list(GET parts 1 input)
  if(NOT EXISTS "${input}")
    message(FATAL_ERROR "cdpr view needs ${input}: apt-get install libjs-three (or set CDPR_THREE_JS, CDPR_ORBIT_CONTROLS_JS)")
  endif()
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp
    COMMAND ${CMAKE_COMMAND} -DINPUT=${input} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp -DNAME=${name}
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
    DEPENDS ${input} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake VERBATIM)
  list(APPEND cdpr_view_assets ${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp)
endforeach()
set_source_files_properties(${cdpr_view_assets} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

add_library(cdpr_studies
  ${cdpr_view_assets}
  numeric_csv.cpp
  sharded_stages.cpp
  calibration/calibration_fit.cpp
  calibration/campaign_design.cpp
  calibration/design_study.cpp
  calibration/calibration_output.cpp
  calibration/calibration_posterior.cpp
  calibration/calibration_parameters.cpp
  calibration/identifiability.cpp
  calibration/measurement_cost.cpp
  calibration/measurement_file.cpp
  calibration/pose_prediction.cpp
  calibration/robot_perturbation.cpp
  calibration/measurement_simulation.cpp
  compensation/command_execution.cpp
  compensation/compensated_errors.cpp
  compensation/correction_table.cpp
  compensation/interpolation_error.cpp
  compensation/table_output.cpp
  evaluation/every_cable_record.cpp
  evaluation/evaluate_points.cpp
  evaluation/orientation_errors.cpp
  evaluation/point_record.cpp
  evaluation/rigid_record.cpp
  evaluation/warm_chain.cpp
  evaluation/set_record.cpp
  evaluation/status_counts.cpp
  experiment/experiment_output.cpp
  experiment/robot_experiment.cpp
  index/global_index.cpp
  index/grid_index.cpp
  index/index_output.cpp
  index/index_settings.cpp
  index/quadratic_cell.cpp
  index/surrogate_index.cpp
  index/every_cable_index.cpp
  index/graded_box.cpp
  index/cell_sums.cpp
  output/gnuplot.cpp
  output/html_report.cpp
  output/view_output.cpp
  output/view_assets.cpp
  view/robot_scene.cpp
  output/pareto_chart.cpp
  output/json_output.cpp
  output/records_csv.cpp
  path/path_command.cpp
  sag/sag_command.cpp
  sag/sag_output.cpp
  sag/sag_study.cpp
  path/path_output.cpp
  path/path_study.cpp
  plan/expectation_check.cpp
  plan/expectation_file.cpp
  plan/expectation_output.cpp
  plan/expression.cpp
  plan/measured_plan.cpp
  plan/plan.cpp
  plan/plan_analysis.cpp
  plan/plan_figures.cpp
  plan/plan_distribution.cpp
  plan/plan_file.cpp
  plan/plan_output.cpp
  plan/plan_overrides.cpp
  plan/plan_report.cpp
  plan/plan_response.cpp
  plan/plan_responses.cpp
  plan/plan_run.cpp
  plan/plan_section.cpp
  plan/responses/box_region.cpp
  plan/responses/compensated_error_at_response.cpp
  plan/responses/compensated_global_index_response.cpp
  plan/responses/truth_model.cpp
  plan/responses/error_of.cpp
  plan/responses/errors_at_response.cpp
  plan/responses/expression_response.cpp
  plan/responses/global_index_response.cpp
  plan/responses/max_error_response.cpp
  plan/responses/measured_response.cpp
  plan/responses/mean_error_at_response.cpp
  plan/responses/path_reach_response.cpp
  plan/responses/pose_list.cpp
  plan/responses/r_v_response.cpp
  plan/responses/rw_max_volume_response.cpp
  plan/responses/settings_json.cpp
  plan/sampling_output.cpp
  plan/sampling_run.cpp
  plan/surface_output.cpp
  plane/plane_command.cpp
  plane/plane_output.cpp
  plane/plane_study.cpp
  study.cpp
  study_context.cpp
  text_input.cpp
  volume/adaptive_field.cpp
  volume/cell_field.cpp
  volume/volume_command.cpp
  volume/volume_options.cpp
  volume/volume_output.cpp
  volume/volume_study.cpp
  workspace/workspace_command.cpp
  workspace/workspace_output.cpp
  workspace/workspace_study.cpp
)
add_library(cdpr::studies ALIAS cdpr_studies)
target_include_directories(cdpr_studies PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(cdpr_studies
  # fmt and toml++ are public: the plan parsers' headers (studies/plan/plan_section.hpp) use them.
  PUBLIC cdpr::core cdpr::engine cdpr::doe cdpr::sensitivity nlohmann_json::nlohmann_json fmt::fmt
         tomlplusplus::tomlplusplus
  PRIVATE muparser::muparser tinyxml2::tinyxml2 md4c::md4c-html Boost::headers $<BUILD_INTERFACE:cdpr_warnings>)

# A user-defined plan in a few lines of C++ (shown in docs/cpp.md).
add_executable(doe_example examples/doe_example.cpp)
target_link_libraries(doe_example PRIVATE cdpr::doe $<BUILD_INTERFACE:cdpr_warnings>)

# A user-defined robot plan (2^(4-1) with the platform mass) through the study engine.
add_executable(mass_plan_example examples/mass_plan_example.cpp)
set_target_properties(mass_plan_example PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(mass_plan_example PRIVATE cdpr::studies fmt::fmt $<BUILD_INTERFACE:cdpr_warnings>)
