# Command-level checks of robust layouts (tests/robust_cli_case.sh): the
# verified yield of `isolayout optimize` against `isolayout tolerance`.
foreach(c tolerance_agrees_normal tolerance_agrees_uniform report_gives_the_yield)
  add_test(NAME robust_cli.${c}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/robust_cli_case.sh $<TARGET_FILE:isolayout_cli>
            ${PROJECT_SOURCE_DIR} ${c})
  set_tests_properties(robust_cli.${c} PROPERTIES TIMEOUT 180 LABELS robust)
endforeach()
