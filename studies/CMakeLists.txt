add_library(cdpr_studies
  cli/bench_command.cpp
  cli/model_flags.cpp
  cli/point_command.cpp
  cli/point_json.cpp
  cli/run_cli.cpp
  cli/study_command.cpp
  engine/checkpoint.cpp
  experiments/paper_doe_study.cpp
  experiments/optimum_study.cpp
  experiments/robot_experiment.cpp
  experiments/young_study.cpp
  engine/evaluate_points.cpp
  engine/interruption.cpp
  engine/point_record.cpp
  engine/progress.cpp
  output/gnuplot.cpp
  output/paper_comparison.cpp
  output/records_csv.cpp
  paper/conclusion_checks.cpp
  paper/paper_report.cpp
  paper/paper_study.cpp
  paper_values.cpp
  section3/path_study.cpp
  section3/plane_study.cpp
  section3/section3_study.cpp
  section3/volume_study.cpp
  stage_cache.cpp
  study_context.cpp
  workspace_study.cpp
)
add_library(cdpr::studies ALIAS cdpr_studies)
target_include_directories(cdpr_studies PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cdpr_studies
  PUBLIC cdpr::core cdpr::doe cdpr::sensitivity CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt TBB::tbb
  PRIVATE cdpr_warnings)

add_executable(cdpr main.cpp)
set_target_properties(cdpr PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(cdpr PRIVATE cdpr::studies cdpr_warnings)

# A user-defined plan in a few lines of C++ (shown in the README).
add_executable(doe_example examples/doe_example.cpp)
target_link_libraries(doe_example PRIVATE cdpr::doe cdpr_warnings)

# A user-defined robot plan (2^(4-1) with the platform mass) through the study engine.
add_executable(mass_plan_example examples/mass_plan_example.cpp)
set_target_properties(mass_plan_example PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(mass_plan_example PRIVATE cdpr::studies cdpr_warnings)
