# Each C test program holds named cases; every case is its own CTest,
# named <program>.<case>.  Add a program with iso_add_test_program().
function(iso_add_test_program prog)
  cmake_parse_arguments(T "" "" "CASES;SOURCES" ${ARGN})
  add_executable(${prog} ${T_SOURCES})
  target_link_libraries(${prog} PRIVATE isolayout m)
  target_include_directories(${prog} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${prog} PRIVATE ${ISO_WARNINGS} ${ISO_FPFLAGS})
  target_compile_definitions(${prog} PRIVATE ISO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  foreach(c ${T_CASES})
    add_test(NAME ${prog}.${c} COMMAND ${prog} ${c})
  endforeach()
endfunction()

# Test programs are listed in tests/*.cmake fragments so that separate
# areas (modal, frf, inputs, ...) can be added independently.
file(GLOB ISO_TEST_FRAGMENTS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
list(SORT ISO_TEST_FRAGMENTS)
foreach(f ${ISO_TEST_FRAGMENTS})
  include(${f})
endforeach()
