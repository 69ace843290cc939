# The torque roll axis, KED shares in any frame, the tra goal and the
# elastic centre (issue 10, item 4).
iso_add_test_program(test_frames
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_frames.c
  CASES
    frames_tra_diagonal_is_crank
    frames_tra_known_angle
    frames_tra_random_parallel
    frames_principal_equals_unrotated
    frames_shares_sum_to_one
    frames_tra_goal_symmetric
    frames_elastic_centre_symmetric
    frames_goal_gradient_fd
)

# Command-line cases: the modes text and JSON outputs, --frame, the elastic
# centre, errors, the best.yaml round trip of crank_axis, frames and tra.
foreach(iso_case modes_tra_text modes_tra_json modes_frame_tra modes_elastic_centre_seed
                 modes_frame_errors best_yaml_round_trip)
  add_test(NAME frames_cli.${iso_case}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/frames_cli_case.sh
                   $<TARGET_FILE:isolayout_cli> ${PROJECT_SOURCE_DIR} ${iso_case})
  set_tests_properties(frames_cli.${iso_case} PROPERTIES TIMEOUT 30 LABELS cli)
endforeach()
