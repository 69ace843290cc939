# The relaxed parts search (src/search/discrete.c) against brute-force
# enumeration on seeded random catalogs: never better, and how often exact.
iso_add_test_program(test_parts_relaxed SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_parts_relaxed.c
  CASES relaxed_against_enumeration)
set_tests_properties(test_parts_relaxed.relaxed_against_enumeration PROPERTIES TIMEOUT 300
                     LABELS parts)
