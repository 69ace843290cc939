# The environments section and the isolator limits as the loader reads and
# writes them: test_env_read.c, one CTest per case (test_env_read.<case>).
set(ISO_ENV_READ_CASES kinds lookup kind_names limits csv_formats csv_relative csv_long
    csv_mutations round_trip round_trip_random round_trip_durations write_none mutations
    products_refused_at_the_boundary)
iso_add_test_program(test_env_read
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_env_read.c
  CASES ${ISO_ENV_READ_CASES})
foreach(iso_case ${ISO_ENV_READ_CASES})
  set_tests_properties(test_env_read.${iso_case} PROPERTIES TIMEOUT 120 LABELS env_read)
endforeach()
