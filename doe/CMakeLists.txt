# Design of experiments: factors, plans, run order and effect analysis.
# Knows nothing about robots; depends on Eigen and Boost.Math (the distributions).
add_library(cdpr_doe
  anova.cpp
  detail/response_check.cpp
  distributions.cpp
  effect_word.cpp
  effects.cpp
  factor.cpp
  factorial_anova.cpp
  factorial_plan.cpp
  fractional_plan.cpp
  half_normal.cpp
  lenth.cpp
  minimum_aberration.cpp
  plackett_burman.cpp
  response_surface_design.cpp
  run_order.cpp
  second_order_model.cpp
)
add_library(cdpr::doe ALIAS cdpr_doe)
target_include_directories(cdpr_doe PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(cdpr_doe PUBLIC Eigen3::Eigen PRIVATE Boost::headers $<BUILD_INTERFACE:cdpr_warnings>)
target_compile_features(cdpr_doe PUBLIC cxx_std_17)
