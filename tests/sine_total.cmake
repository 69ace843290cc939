# A sine environment's exact total transmitted force (tests/test_sine_total.c):
# in-phase forces give the components' norm, a circular force its radius (not
# sqrt 2 times it), and on seeded random layouts the largest of sampled
# instants, between each component's maximum and their norm.
iso_add_test_program(test_sine_total
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_sine_total.c
  CASES
    sine_total_in_phase
    sine_total_circular
    sine_total_random
)
