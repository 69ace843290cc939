# "Numbers that lie" at the command line (issue 13): no non-finite number is
# printed as a result, overflowing responses are errors naming the
# environment and the quantity, text tables stay readable, and what can be
# computed (a wide frf grid, tiny frequencies, a long gap in a record, tiny
# but consistent units) is.  One CTest, numbers_cli.<case>, per case of
# tests/numbers_cli_case.sh.
set(ISO_NUMBERS_CLI_CASES
  response_static_load_refused
  response_static_overflow_exit3
  response_half_sine_overflow_exit3
  response_duration_refused
  response_long_gap_works
  response_fractions_readable
  modes_huge_frequency_readable
  modes_tiny_units_no_warning
  modes_out_of_scale_refused
  frf_wide_range
  frf_tiny_frequency_is_one
  optimize_nonfinite_goals_unmet
)
foreach(iso_case ${ISO_NUMBERS_CLI_CASES})
  add_test(NAME numbers_cli.${iso_case}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/numbers_cli_case.sh
                   $<TARGET_FILE:isolayout_cli> ${iso_case})
  set_tests_properties(numbers_cli.${iso_case} PROPERTIES TIMEOUT 60 LABELS numbers_cli)
endforeach()
