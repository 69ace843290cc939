# The problem loader from memory and from files: test_load.c, one CTest per
# case (load.<case>).
iso_add_test_program(load
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_load.c
  CASES yaml_json_same inertia_list inertia_products inertia_tensor defaults_fill
        default_names damping_q seed_file length_respected many_isolators
        diag_positions diag_files diag_one_line body_scale)
foreach(iso_case yaml_json_same inertia_list inertia_products inertia_tensor defaults_fill
                 default_names damping_q seed_file length_respected many_isolators
                 diag_positions diag_files diag_one_line body_scale)
  set_tests_properties(load.${iso_case} PROPERTIES TIMEOUT 30 LABELS load)
endforeach()
