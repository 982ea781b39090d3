# The command line: the only code that knows CLI11. cdpr_app is the whole CLI as a library
# (the tests drive it in-process); the cdpr executable is a thin shell over it.
add_library(cdpr_app
  analyze_command.cpp
  bench_command.cpp
  calibration_bench.cpp
  catenary_bench.cpp
  calibrate_command.cpp
  model_flags.cpp
  compensate_command.cpp
  compensate_every_cable.cpp
  correction_table_command.cpp
  import_command.cpp
  view_command.cpp
  point_command.cpp
  catenary_report.cpp
  point_json.cpp
  point_text.cpp
  rigid_bench.cpp
  rigid_point.cpp
  robots_bench.cpp
  volume_bench.cpp
  batch_bench.cpp
  warm_start_bench.cpp
  run_cli.cpp
  run_command.cpp
  study_command.cpp
  study_options.cpp
  study_registry.cpp
)
add_library(cdpr::app ALIAS cdpr_app)
target_include_directories(cdpr_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cdpr_app
  PUBLIC cdpr::paper cdpr::studies CLI11::CLI11
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json cdpr_warnings)

add_executable(cdpr main.cpp)
set_target_properties(cdpr PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(cdpr PRIVATE cdpr::app cdpr_warnings)
