# Bad environments sections, time-history CSVs and isolator limits
# (rated_load, sway_space): one CTest, env_inputs.<case>, per line of
# tests/env_inputs/expected.txt ("FILE LINE COL MESSAGE-SUBSTRING"; <case>
# is FILE without its extension).  The driver is tests/run_input_case.sh
# (the bad-input cases' script, used as it is): it runs `isolayout check`
# and `isolayout modes` on the file and checks the exit status 2, the empty
# stdout and the one FILE:LINE:COL diagnostic on stderr.
set(ISO_ENV_INPUTS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/env_inputs)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${ISO_ENV_INPUTS_DIR}/expected.txt)

file(READ ${ISO_ENV_INPUTS_DIR}/expected.txt iso_env_manifest)
# Only the names are needed here; brackets and semicolons in the messages
# would upset CMake's list splitting.
string(REPLACE ";" "_" iso_env_manifest "${iso_env_manifest}")
string(REPLACE "[" "_" iso_env_manifest "${iso_env_manifest}")
string(REPLACE "]" "_" iso_env_manifest "${iso_env_manifest}")
string(REPLACE "\n" ";" iso_env_manifest "${iso_env_manifest}")

foreach(iso_line IN LISTS iso_env_manifest)
  if(iso_line MATCHES "^([^# ][^ ]*) [0-9]+ [0-9]+ ")
    set(iso_file ${CMAKE_MATCH_1})
    string(REGEX REPLACE "\\.[^.]*$" "" iso_case "${iso_file}")
    add_test(NAME env_inputs.${iso_case}
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_input_case.sh
                     $<TARGET_FILE:isolayout_cli> ${ISO_ENV_INPUTS_DIR} ${iso_file})
    set_tests_properties(env_inputs.${iso_case} PROPERTIES TIMEOUT 60 LABELS env_inputs)
  elseif(NOT iso_line MATCHES "^(#.*)?$")
    message(FATAL_ERROR "tests/env_inputs/expected.txt: cannot read the line '${iso_line}'")
  endif()
endforeach()
