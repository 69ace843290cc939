# Command-level checks of `isolayout optimize`.
foreach(c nested_out_dir json_is_the_summary best_reanalyzes_to_same_modes unmet_exit_1
          bad_input_no_output no_design_section deterministic grms_goal_met_when_reanalyzed
          best_loads_with_long_history every_written_problem_loads parts_named_everywhere
          sweep_rows_name_parts)
  add_test(NAME optimize_cli.${c}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/optimize_cli_case.sh $<TARGET_FILE:isolayout_cli>
            ${PROJECT_SOURCE_DIR} ${c})
  set_tests_properties(optimize_cli.${c} PROPERTIES TIMEOUT 120)
endforeach()
# It optimizes every shipped study in turn, the robust ones (64 sample solves
# an evaluation) included: several minutes in a sanitizer build.
set_tests_properties(optimize_cli.every_written_problem_loads PROPERTIES TIMEOUT 600)
