# best.yaml keeps the problem's named frames (issue 10): `modes best.yaml
# --frame NAME` gives the original's KED table at the best layout, and the
# file round-trips (tests/best_frames_case.sh).
foreach(iso_case best_frames_modes best_frames_round_trip)
  add_test(NAME best_frames_cli.${iso_case}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/best_frames_case.sh
                   $<TARGET_FILE:isolayout_cli> ${PROJECT_SOURCE_DIR} ${iso_case})
  set_tests_properties(best_frames_cli.${iso_case} PROPERTIES TIMEOUT 60 LABELS cli)
endforeach()
