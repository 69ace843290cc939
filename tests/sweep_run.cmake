# The threaded sweep runner, its journal and report (src/sweep/sweep_run.c,
# src/report/sweep_report.c), and `isolayout sweep` / `isolayout tolerance` from
# the command line (tests/sweep_resume.sh: kill -9, power loss, Ctrl-C,
# --restart, a changed sweep, --check, --baseline, --jobs, the size limit,
# tolerance diagnostics, a bad baseline, a results write failure).  The resume
# cases take a few seconds in a release build; the timeouts leave room for
# sanitizer builds, several times slower.
set(ISO_SWEEP_RUN_CASES
  number_format_matches_printf
  rows_identical_for_any_thread_count
  optimize_rows_identical
  stop_then_resume
  optimize_stop_then_resume
  finished_case_written_without_waiting
  directory_lock_refuses_a_second_holder
  foreign_directory_refused_user_files_kept
  torn_journal_lines_rerun
  changed_sweep_refused_unless_restart
  failed_cases_recorded
  response_columns
  yield_of_one_spring
  wilson_interval_known_values
  corners_scale_frequencies
  baseline_lists_changed_cases
  pictures_of_a_constant_mode
  baseline_check_refuses_and_warns
  estimate_matches_written_bytes
  estimate_of_a_huge_sweep
  journal_resume_memory_bounded
  journal_long_lines
)
iso_add_test_program(test_sweep_run SOURCES test_sweep_run.c CASES ${ISO_SWEEP_RUN_CASES})
foreach(c ${ISO_SWEEP_RUN_CASES})
  set_tests_properties(test_sweep_run.${c} PROPERTIES TIMEOUT 60 LABELS sweep)
endforeach()

set(ISO_SWEEP_CLI_CASES
  kill9_resume
  power_loss_resume
  sigint_resume
  concurrent_refused
  journal_write_fails
  restart
  changed_sweep_refused
  check_only
  jobs_identical
  baseline
  tolerance
  size_refused_over_limit
  size_outputs_shrink
  tolerance_errors_positioned
  baseline_bad_refused
  results_write_fails
)
foreach(c ${ISO_SWEEP_CLI_CASES})
  add_test(NAME sweep_cli.${c}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sweep_resume.sh $<TARGET_FILE:isolayout_cli>
            ${PROJECT_SOURCE_DIR} ${c})
  set_tests_properties(sweep_cli.${c} PROPERTIES TIMEOUT 120 LABELS sweep)
endforeach()
