# Sweep files and their cases (src/sweep/sweep.c): grid order, log ranges, latin
# hypercube strata, case independence, tolerance statistics, fingerprints,
# design copies and bounds.  The same program checks the bad sweep files of
# tests/sweep_inputs/ (tests/sweep_inputs.cmake).
set(ISO_SWEEP_PLAN_CASES
  grid_order_two
  grid_order_three
  grid_log_range
  lhs_strata
  mc_independent
  tolerance_normal_stats
  tolerance_uniform_bounds
  tolerance_equals_file
  tolerance_diagnostics_positioned
  negative_stiffness_fails
  column_twice
  limits_and_damping
  fingerprint_changes
  design_clone_bounds
  design_case_order
)
iso_add_test_program(test_sweep_plan SOURCES test_sweep_plan.c CASES ${ISO_SWEEP_PLAN_CASES})
set_tests_properties(test_sweep_plan.tolerance_normal_stats test_sweep_plan.tolerance_uniform_bounds
                     PROPERTIES TIMEOUT 120)
