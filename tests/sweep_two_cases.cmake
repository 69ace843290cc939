# A two-case sweep finishes (its summary once hung in the histograms).
add_test(NAME sweep_cli.two_cases_finish
  COMMAND sh -c "rm -rf \"$1\" && \"$0\" sweep ${CMAKE_CURRENT_SOURCE_DIR}/sweep_two_cases.yaml --out \"$1\" --jobs 1 >/dev/null; st=$?; [ $st -le 1 ] && [ -s \"$1/summary.md\" ] && [ -s \"$1/frequencies.svg\" ]"
          $<TARGET_FILE:isolayout_cli> ${CMAKE_CURRENT_BINARY_DIR}/sweep_two_cases.out)
set_tests_properties(sweep_cli.two_cases_finish PROPERTIES TIMEOUT 60)
