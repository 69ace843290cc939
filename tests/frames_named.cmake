# The problem file's frames: section: named {axes, origin} frames for the
# KED table of `isolayout modes --frame NAME` and a decoupling goal's
# `frame: NAME` (issue 10, part 4; docs/problem-format.md).
iso_add_test_program(test_frames_named
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_frames_named.c
  CASES
    frames_named_principal_diagonal
    frames_named_equals_principal
    frames_named_model_shares
    frames_named_goal_is_inline
    frames_named_find
    frames_named_elastic_centre_turned
)

foreach(iso_case modes_named_text modes_named_json modes_named_unknown modes_named_origin)
  add_test(NAME frames_named_cli.${iso_case}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/frames_named_case.sh
                   $<TARGET_FILE:isolayout_cli> ${PROJECT_SOURCE_DIR} ${iso_case})
  set_tests_properties(frames_named_cli.${iso_case} PROPERTIES TIMEOUT 30 LABELS cli)
endforeach()
