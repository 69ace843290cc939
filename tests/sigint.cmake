# Ctrl-C during optimize writes the best layout so far.
add_test(NAME cli.optimize_sigint_writes_best
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sigint_case.sh $<TARGET_FILE:isolayout_cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.optimize_sigint_writes_best PROPERTIES TIMEOUT 60)
