# Command-level checks of `isolayout response`.
foreach(c json_shape loads_json one_environment unknown_environment no_environments out_dir_files exceeded_exit_1)
  add_test(NAME response_cli.${c}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/response_cli_case.sh $<TARGET_FILE:isolayout_cli>
            ${PROJECT_SOURCE_DIR} ${c})
  set_tests_properties(response_cli.${c} PROPERTIES TIMEOUT 60)
endforeach()
