# Bad sweep files (tests/sweep_inputs/): one CTest per line of
# tests/sweep_inputs/expected.txt, run by tests/run_sweep_input_case.sh with
# the library checker (test_sweep_plan --input, tests/sweep_plan.cmake) and
# `isolayout sweep FILE --check`.
set(ISO_SWEEP_INPUTS ${CMAKE_CURRENT_SOURCE_DIR}/sweep_inputs)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ISO_SWEEP_INPUTS}/expected.txt)
file(READ ${ISO_SWEEP_INPUTS}/expected.txt iso_sweep_manifest)
# Only the names are needed here (the script reads the rest); brackets and
# semicolons in the messages would upset CMake's list splitting.
string(REPLACE ";" "_" iso_sweep_manifest "${iso_sweep_manifest}")
string(REPLACE "[" "_" iso_sweep_manifest "${iso_sweep_manifest}")
string(REPLACE "]" "_" iso_sweep_manifest "${iso_sweep_manifest}")
string(REPLACE "\n" ";" iso_sweep_manifest "${iso_sweep_manifest}")
foreach(line IN LISTS iso_sweep_manifest)
  if(line MATCHES "^([^#@ ][^@ ]*)(@[^ ]+)? [0-9]+ [0-9]+ ")
    set(file ${CMAKE_MATCH_1})
    string(REGEX REPLACE "\\.[^.]*$" "" case "${file}")
    add_test(NAME sweep_inputs.${case}
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_sweep_input_case.sh
                     $<TARGET_FILE:test_sweep_plan> $<TARGET_FILE:isolayout_cli>
                     ${ISO_SWEEP_INPUTS} ${file})
    set_tests_properties(sweep_inputs.${case} PROPERTIES TIMEOUT 60 LABELS sweep_inputs)
  elseif(NOT line MATCHES "^(#.*)?$")
    message(FATAL_ERROR "tests/sweep_inputs/expected.txt: cannot read the line '${line}'")
  endif()
endforeach()
