cdpr_add_test_suite(doe_tests
  SOURCES
    anova_test.cpp
    distributions_test.cpp
    effect_word_test.cpp
    effects_test.cpp
    factor_test.cpp
    factorial_anova_test.cpp
    factorial_plan_test.cpp
    fractional_plan_test.cpp
    half_normal_test.cpp
    lenth_test.cpp
    minimum_aberration_test.cpp
    plackett_burman_test.cpp
    run_order_test.cpp
  LIBS cdpr::doe Boost::headers  # Boost.Math: reference p-values of factorial_anova_test
)
