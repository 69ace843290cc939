# Bad problem files: one CTest, inputs.<case>, per line of
# tests/inputs/expected.txt ("FILE LINE COL MESSAGE-SUBSTRING"; <case> is
# FILE without its extension).  tests/run_input_case.sh runs `isolayout check`
# and `isolayout modes` on the file and checks the exit status, the output
# and the FILE:LINE:COL diagnostic.
set(ISO_INPUTS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/inputs)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ISO_INPUTS_DIR}/expected.txt)

file(READ ${ISO_INPUTS_DIR}/expected.txt iso_inputs_manifest)
# Only the names are needed here (the script reads the rest); brackets and
# semicolons in the messages would upset CMake's list splitting.
string(REPLACE ";" "_" iso_inputs_manifest "${iso_inputs_manifest}")
string(REPLACE "[" "_" iso_inputs_manifest "${iso_inputs_manifest}")
string(REPLACE "]" "_" iso_inputs_manifest "${iso_inputs_manifest}")
string(REPLACE "\n" ";" iso_inputs_manifest "${iso_inputs_manifest}")

# Cases that take seconds even in a Release build: refusing 8 million YAML
# nodes (ISO_PROBLEM_MAX_NODES) costs the loader some 750 MB and 8 s.
set(ISO_INPUTS_HEAVY too_many_nodes)

foreach(iso_line IN LISTS iso_inputs_manifest)
  if(iso_line MATCHES "^([^# ][^ ]*) [0-9]+ [0-9]+ ")
    set(iso_file ${CMAKE_MATCH_1})
    string(REGEX REPLACE "\\.[^.]*$" "" iso_case "${iso_file}")
    add_test(NAME inputs.${iso_case}
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_input_case.sh
                     $<TARGET_FILE:isolayout_cli> ${ISO_INPUTS_DIR} ${iso_file})
    set_tests_properties(inputs.${iso_case} PROPERTIES TIMEOUT 30 LABELS inputs)
    if(iso_case IN_LIST ISO_INPUTS_HEAVY)
      # 8-15 s a run in Release, some 25 s under the sanitizers: 55 s for each
      # of the two runs, alone (a loaded machine doubles the time).
      set_tests_properties(inputs.${iso_case} PROPERTIES TIMEOUT 120 RUN_SERIAL ON
                           ENVIRONMENT ISO_CASE_TIMEOUT=55)
    endif()
  elseif(NOT iso_line MATCHES "^(#.*)?$")
    message(FATAL_ERROR "tests/inputs/expected.txt: cannot read the line '${iso_line}'")
  endif()
endforeach()
