# The reproduction of the paper: its values in one table, its claims in one list, its
# studies (§3 robots, the 2^3 plan, the optimum map, the Young's modulus sweep), the report
# and `cdpr check`, and their commands; and the paper's questions asked of CoGiRo
# (cogiro_study). Built on studies/; knows nothing of CLI11.
add_library(cdpr_paper
  check.cpp
  claims.cpp
  claims_output.cpp
  cogiro_output.cpp
  cogiro_report.cpp
  cogiro_study.cpp
  robots_study.cpp
  robots_output.cpp
  commands/check_command.cpp
  commands/cogiro_command.cpp
  commands/robots_command.cpp
  commands/conventions_command.cpp
  commands/doe_command.cpp
  commands/optimum_command.cpp
  commands/paper_command.cpp
  commands/plan_flags.cpp
  commands/compensation_command.cpp
  commands/redundancy_command.cpp
  commands/section3_command.cpp
  commands/young_command.cpp
  comparison.cpp
  comparison_output.cpp
  conventions.cpp
  conventions_output.cpp
  conventions_report.cpp
  doe_output.cpp
  doe_study.cpp
  index_benchmark.cpp
  optimum_output.cpp
  optimum_study.cpp
  paper_plan.cpp
  paper_study.cpp
  paper_values.cpp
  compensation_output.cpp
  compensation_study.cpp
  redundancy_study.cpp
  report.cpp
  section3.cpp
  section3_output.cpp
  section3_studies.cpp
  young_output.cpp
  young_study.cpp
)
add_library(cdpr::paper ALIAS cdpr_paper)
target_include_directories(cdpr_paper PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cdpr_paper
  PUBLIC cdpr::studies
  PRIVATE fmt::fmt cdpr_warnings)
