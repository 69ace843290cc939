# Allocation-failure loops (tests/test_oom.c): the k-th allocation the
# library makes fails, k = 1, 2, ... until a run completes.  The malloc
# family is wrapped at link time, so only the library's own calls (its
# objects are linked statically) are counted and failed.
iso_add_test_program(oom
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_oom.c
  CASES load load_frames modal optimize response sweep)
target_link_options(oom PRIVATE
  "LINKER:--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=strdup,--wrap=strndup")
foreach(iso_case load load_frames modal optimize response sweep)
  set_tests_properties(oom.${iso_case} PROPERTIES TIMEOUT 300 LABELS oom)
endforeach()
