# The trade-off of two objectives (src/search/pareto.c, isolayout pareto):
# a front known in closed form, the dominance filter against a table and
# seeded identities, the report's files; the objective lists the commands
# refuse (tests/pareto_inputs/, run by tests/pareto_cli_case.sh).
set(ISO_PARETO_CASES
  front_closed_form
  front_frequency_limited
  margin_second_limits_first
  refuses_bad_requests
  interrupted_keeps_first
  dominated_table
  dominated_random_identities
  report_files_load_back
)
iso_add_test_program(test_pareto SOURCES test_pareto.c CASES ${ISO_PARETO_CASES})
foreach(c ${ISO_PARETO_CASES})
  set_tests_properties(test_pareto.${c} PROPERTIES TIMEOUT 120 LABELS pareto)
endforeach()

set(dir ${CMAKE_CURRENT_SOURCE_DIR}/pareto_inputs)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${dir}/expected.txt)
file(STRINGS ${dir}/expected.txt pareto_lines REGEX "^[^# ]")
foreach(line IN LISTS pareto_lines)
  string(REGEX MATCH "^[^ ]+" file "${line}")
  string(REGEX REPLACE "\\.[^.]*$" "" case "${file}")
  add_test(NAME pareto_inputs.${case}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/pareto_cli_case.sh
                   $<TARGET_FILE:isolayout_cli> ${dir} ${file})
  set_tests_properties(pareto_inputs.${case} PROPERTIES TIMEOUT 60 LABELS pareto)
endforeach()

# A real run with dominated points (tests/pareto_run_case.sh).
add_test(NAME pareto_cli.dominated_removed
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/pareto_run_case.sh $<TARGET_FILE:isolayout_cli>
                 ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(pareto_cli.dominated_removed PROPERTIES TIMEOUT 120 LABELS pareto)
