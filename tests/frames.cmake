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
