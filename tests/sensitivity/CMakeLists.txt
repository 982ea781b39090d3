cdpr_add_test_suite(sensitivity_tests
  SOURCES
    constrained_optimum_test.cpp
    crossings_test.cpp
    distribution_test.cpp
    golden_section_test.cpp
    line_fit_test.cpp
    sobol_indices_test.cpp
    lattice_rule_test.cpp
    sobol_points_test.cpp
    minima_locus_test.cpp
    morris_test.cpp
    sweep_test.cpp
    uncertainty_band_test.cpp
  LIBS cdpr::sensitivity
)
