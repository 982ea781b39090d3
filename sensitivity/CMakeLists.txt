# Sensitivity analysis: sweeps of response functions, loci of minima, line fits, constrained
# optima, uncertainty bands and curve crossings; input distributions, Monte Carlo, Latin
# hypercube and Sobol' points, rank-1 lattice rules, Sobol' indices with bootstrap intervals, Morris screening. Knows nothing about robots; depends only on
# Eigen, TBB, Boost.Math, Boost.Random and the standard library.
add_library(cdpr_sensitivity
  constrained_optimum.cpp
  crossings.cpp
  detail/checks.cpp
  distribution.cpp
  golden_section.cpp
  line_fit.cpp
  minima_locus.cpp
  morris.cpp
  sample_statistics.cpp
  sobol_indices.cpp
  lattice_rule.cpp
  sobol_points.cpp
  sweep.cpp
  uncertainty_band.cpp
  unit_designs.cpp
)
add_library(cdpr::sensitivity ALIAS cdpr_sensitivity)
target_include_directories(cdpr_sensitivity PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(cdpr_sensitivity PUBLIC Eigen3::Eigen TBB::tbb PRIVATE Boost::headers $<BUILD_INTERFACE:cdpr_warnings>)
target_compile_features(cdpr_sensitivity PUBLIC cxx_std_17)
