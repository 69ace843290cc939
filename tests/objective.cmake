# The objective layer (src/search/objective.c): goal penalties against the
# documented formulas, the mode -> DOF assignment against brute force, and
# the analytic gradients against central finite differences.
set(ISO_OBJECTIVE_CASES
  assign_brute_force
  assign_distinct_row_maxima
  assign_shared_dominant
  goal_band_all
  goal_band_list
  goal_band_dof
  goal_target
  goal_decoupling
  goal_decoupling_dofs
  goal_separation
  weights_and_sum
  hard_goals
  gradient_fd
  gradient_lnf
  assign_on_layouts
  repeated_points
  degenerate_zero_stiffness
  degenerate_rejected_layout
  env_goal_nonfinite_never_satisfied
)
iso_add_test_program(test_objective SOURCES test_objective.c CASES ${ISO_OBJECTIVE_CASES})
foreach(c ${ISO_OBJECTIVE_CASES})
  set_tests_properties(test_objective.${c} PROPERTIES TIMEOUT 60 LABELS objective)
endforeach()
