# Robust layouts (src/search/robust.c): yields against closed forms of a
# one-spring body, common random numbers, the search's near solves against
# LAPACK, the Wilson interval, the optimizer's yield constraint and objective.
set(ISO_ROBUST_CASES
  one_spring_normal_closed_form
  one_spring_uniform_closed_form
  one_spring_mass_closed_form
  crn_deterministic
  zero_tolerance_yield_one
  search_set_matches_lapack
  env_goals_search_set_matches_lapack
  robust_section_written_back
  wilson_interval_formula
  verify_seed_derived
  optimize_min_yield
  optimize_min_yield_nlopt
  optimize_maximize_yield
)
iso_add_test_program(test_robust SOURCES test_robust.c CASES ${ISO_ROBUST_CASES})
foreach(c ${ISO_ROBUST_CASES})
  set_tests_properties(test_robust.${c} PROPERTIES TIMEOUT 120 LABELS robust)
endforeach()
