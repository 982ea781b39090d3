add_library(cdpr_core
  all_cable_equilibrium.cpp
  all_cable_problem.cpp
  cable_derivatives.cpp
  cable_law.cpp
  commanded_lengths.cpp
  compensation.cpp
  force_distribution.cpp
  model_serialisation.cpp
  parameters.cpp
  parameter_values.cpp
  equilibrium_model.cpp
  equilibrium_sensitivity.cpp
  cable_sets.cpp
  convex_hull.cpp
  catenary_balance.cpp
  catenary_equilibrium.cpp
  elastic_catenary.cpp
  sagging_cable.cpp
  degm_problem.cpp
  degm_solver.cpp
  pulley.cpp
  frame.cpp
  column_search.cpp
  largest_box.cpp
  point_evaluation.cpp
  presets.cpp
  redundant_compensation.cpp
  random_points.cpp
  workspace.cpp
  rigid_catenary.cpp
  rigid_equilibrium.cpp
  rigid_problem.cpp
  rigid_energy_newton.cpp
  robot.cpp
  rotation.cpp
  robot_file.cpp
  text_suggestion.cpp
  trilateration.cpp
)
add_library(cdpr::core ALIAS cdpr_core)
target_include_directories(cdpr_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(cdpr_core
  PUBLIC Eigen3::Eigen Ceres::ceres
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json $<BUILD_INTERFACE:cdpr_warnings>)
