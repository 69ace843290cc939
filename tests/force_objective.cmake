# The force objectives {minimize: mount_force} and {minimize: transmitted_force}
# (tests/test_force_objective.c): closed-form optima of a torque on a symmetric
# layout and of an undamped two-frequency dwell, searched alone and as pareto's
# two objectives, and their write and read through best.yaml's form.
set(ISO_FORCE_OBJECTIVE_CASES
  mount_force_interior_optimum
  mount_force_axis_bound_optimum
  mount_force_one_isolator
  transmitted_force_interior_optimum
  pareto_two_mount_forces
  pareto_zero_quantity
  objectives_read_back
)
iso_add_test_program(test_force_objective SOURCES test_force_objective.c
                     CASES ${ISO_FORCE_OBJECTIVE_CASES})
foreach(c ${ISO_FORCE_OBJECTIVE_CASES})
  set_tests_properties(test_force_objective.${c} PROPERTIES TIMEOUT 120 LABELS objective)
endforeach()
