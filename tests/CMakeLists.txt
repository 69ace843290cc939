# Each C test program holds named cases; every case is its own CTest,
# named <program>.<case>.  Add a program with iso_add_test_program().
function(iso_add_test_program prog)
  cmake_parse_arguments(T "" "" "CASES;SOURCES" ${ARGN})
  add_executable(${prog} ${T_SOURCES})
  target_link_libraries(${prog} PRIVATE isolayout_internal m)
  target_include_directories(${prog} PRIVATE ${ISO_PRIVATE_INCLUDES} ${CMAKE_CURRENT_SOURCE_DIR}
                             ${PLPLOT_INCLUDE_DIRS}) # plot_int.h
  target_compile_options(${prog} PRIVATE ${ISO_WARNINGS} ${ISO_FPFLAGS})
  target_compile_definitions(${prog} PRIVATE ISO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  foreach(c ${T_CASES})
    add_test(NAME ${prog}.${c} COMMAND ${prog} ${c})
  endforeach()
endfunction()

# Malformed-input cases: one CTest, <area>.<case>, per line of
# tests/<area>/expected.txt ("FILE LINE COL MESSAGE-SUBSTRING"; <case> is FILE
# without its extension).  tests/run_input_case.sh runs `isolayout check` and
# `isolayout modes` on the file and checks the exit status 2, the empty stdout
# and the one FILE:LINE:COL diagnostic on stderr.
function(iso_add_input_cases area timeout)
  set(dir ${CMAKE_CURRENT_SOURCE_DIR}/${area})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${dir}/expected.txt)
  file(READ ${dir}/expected.txt manifest)
  # Only the names are needed here (the script reads the rest); brackets and
  # semicolons in the messages would upset CMake's list splitting.
  string(REPLACE ";" "_" manifest "${manifest}")
  string(REPLACE "[" "_" manifest "${manifest}")
  string(REPLACE "]" "_" manifest "${manifest}")
  string(REPLACE "\n" ";" manifest "${manifest}")
  foreach(line IN LISTS manifest)
    if(line MATCHES "^([^# ][^ ]*) [0-9]+ [0-9]+ ")
      set(file ${CMAKE_MATCH_1})
      string(REGEX REPLACE "\\.[^.]*$" "" case "${file}")
      add_test(NAME ${area}.${case}
               COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_input_case.sh
                       $<TARGET_FILE:isolayout_cli> ${dir} ${file})
      set_tests_properties(${area}.${case} PROPERTIES TIMEOUT ${timeout} LABELS ${area})
    elseif(NOT line MATCHES "^(#.*)?$")
      message(FATAL_ERROR "tests/${area}/expected.txt: cannot read the line '${line}'")
    endif()
  endforeach()
endfunction()

# Test programs are listed in tests/*.cmake fragments so that separate
# areas (modal, frf, inputs, ...) can be added independently.
file(GLOB ISO_TEST_FRAGMENTS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
list(SORT ISO_TEST_FRAGMENTS)
foreach(f ${ISO_TEST_FRAGMENTS})
  include(${f})
endforeach()

# The layers of src/ call only downward and no two files call each other
# (scripts/check-layers.sh: the includes, and the symbols the library's
# object files define and use).
add_test(NAME layers COMMAND sh ${PROJECT_SOURCE_DIR}/scripts/check-layers.sh $<TARGET_OBJECTS:isolayout>
         COMMAND_EXPAND_LISTS)
