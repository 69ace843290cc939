# auto's objective phase on a decoupling objective (the epigraph of the
# smallest share): a known symmetric optimum, the value's identity, seeds.
set(ISO_AUTO_OBJECTIVE_CASES
  decoupling_reaches_the_symmetric_optimum
  decoupling_value_is_the_layouts_share
  decoupling_is_deterministic
)
iso_add_test_program(test_auto_objective SOURCES test_auto_objective.c
                     CASES ${ISO_AUTO_OBJECTIVE_CASES})
foreach(c ${ISO_AUTO_OBJECTIVE_CASES})
  set_tests_properties(test_auto_objective.${c} PROPERTIES TIMEOUT 60 LABELS optimize)
endforeach()
