# A sweep refuses a base whose design lists two objectives only when it
# optimizes (tests/sweep_inputs/optimize_two_objectives.yaml): with action
# modes the same base is a valid sweep, `sweep --check` exits 0.
add_test(NAME sweep_modes_two_objectives
         COMMAND $<TARGET_FILE:isolayout_cli> sweep
                 ${CMAKE_CURRENT_SOURCE_DIR}/sweep_modes_two_objectives.yaml --check)
set_tests_properties(sweep_modes_two_objectives PROPERTIES TIMEOUT 60 LABELS sweep_inputs)
