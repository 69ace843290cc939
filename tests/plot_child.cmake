# Pictures drawn in a child process (src/report/plot_child.c): test_plot_child.c.
iso_add_test_program(plot_child
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_child.c
  CASES picture_reaches_file crash_is_eio failure_passed_on hang_is_killed two_value_histogram)
target_link_libraries(plot_child PRIVATE PkgConfig::PLPLOT)
foreach(iso_case picture_reaches_file crash_is_eio failure_passed_on hang_is_killed two_value_histogram)
  set_tests_properties(plot_child.${iso_case} PROPERTIES TIMEOUT 120 LABELS plot)
endforeach()
