# Parts and linked variables (src/search/discrete.c, design_parts.c,
# src/io/part_read.c): the mixed search against brute force, the relaxed
# path, factor links, best.yaml's round trip.
set(ISO_PARTS_CASES
  mixed_equals_brute_force
  relaxed_search_is_valid
  relaxed_finds_the_target_part
  factor_equals_hand_written
  factor_gradient_matches_differences
  best_yaml_round_trips_the_parts)
iso_add_test_program(test_parts SOURCES test_parts.c CASES ${ISO_PARTS_CASES})
foreach(c ${ISO_PARTS_CASES})
  set_tests_properties(test_parts.${c} PROPERTIES TIMEOUT 120 LABELS parts)
endforeach()
