# Command-line tests: one CTest, cli.<case>, per case of tests/run_cli_case.sh
# (exit statuses, stdout and stderr of modes/check/frf/bench and usage errors).
set(ISO_CLI_CASES
  modes_json
  modes_frequencies
  modes_seed2
  frf_csv
  frf_csv_points
  frf_json
  frf_no_damping
  usage_unknown_option
  usage_missing_input
  usage_input_w
  usage_input_rotation
  usage_load_at_without_load
  usage_load_at_two_numbers
  frf_load_json
  frf_forces_csv
  usage_input_no_value
  usage_fmax_below_fmin
  usage_fmin_zero
  usage_fmax_nan
  usage_points_one
  usage_points_negative
  usage_at_two_numbers
  usage_csv_and_json
  usage_frf_missing_file
  usage_unknown_command
  usage_no_command
  usage_modes_unknown_option
  usage_modes_two_files
  usage_check_no_file
  usage_bench_zero
  usage_bench_not_a_number
  help
  version
  bench_json
  check_ok
  check_bad_file
  single_isolator
)
foreach(iso_case ${ISO_CLI_CASES})
  add_test(NAME cli.${iso_case}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_cli_case.sh
                   $<TARGET_FILE:isolayout_cli> ${PROJECT_SOURCE_DIR} ${iso_case})
  set_tests_properties(cli.${iso_case} PROPERTIES TIMEOUT 30 LABELS cli)
endforeach()
