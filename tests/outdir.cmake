# Output directories (src/util/outdir.c, isolayout/outdir.h): safe names,
# planted symlinks, the lock, foreign directories, --force/--restart,
# pruning; and the same attacks on the commands that write directories
# (tests/outdir_attack.sh).
set(ISO_OUTDIR_CASES
  stems_of_hostile_names
  unsafe_names_refused
  planted_symlinks_never_followed
  lock_refuses_a_second_holder
  foreign_directory_force_and_restart
  replace_prunes_the_previous_run
  unusable_paths_refused
  threads_share_a_directory
)
iso_add_test_program(test_outdir SOURCES test_outdir.c CASES ${ISO_OUTDIR_CASES})
target_link_libraries(test_outdir PRIVATE Threads::Threads)
foreach(c ${ISO_OUTDIR_CASES})
  set_tests_properties(test_outdir.${c} PROPERTIES TIMEOUT 60 LABELS outdir)
endforeach()

set(ISO_OUTDIR_CLI_CASES
  response_names_stay_inside
  optimize_names_stay_inside
  symlinks_planted_everywhere
  concurrent_optimize_refused
  sigterm_writes_best
  out_is_not_a_directory
  foreign_directory_refused
  previous_run_pruned
  lock_removed_mid_run
)
foreach(c ${ISO_OUTDIR_CLI_CASES})
  add_test(NAME outdir_cli.${c}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/outdir_attack.sh $<TARGET_FILE:isolayout_cli>
            ${PROJECT_SOURCE_DIR} ${c})
  set_tests_properties(outdir_cli.${c} PROPERTIES TIMEOUT 300 LABELS outdir)
endforeach()
