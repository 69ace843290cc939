# Mount models and units (issue 10): hysteretic SDOF peak, the complex
# modal solve against a direct physical solve, the modal path without loss
# factors, static sag on the static stiffness, mm-N-kg against SI, axes
# against rotation angles, rotation orders, orthonormalized axes, the
# best.yaml round trip of the new keys.
iso_add_test_program(test_mount
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_mount.c
  CASES
    mount_sdof_loss_peak
    mount_loss_matches_direct_solve
    mount_psd_loss_sdof_integral
    mount_no_loss_is_modal_path
    mount_static_sag_uses_static_stiffness
    mount_mm_units_match_si
    mount_axes_give_rotation_k
    mount_rotation_orders_by_hand
    mount_axes_orthonormalized
    mount_write_round_trip
    mount_default_axes
)

# Command-line cases: the mode-to-DOF assignment, plausibility warnings,
# mm-N-kg outputs, frf's refined peaks against the closed form.
foreach(iso_case modes_assignment_distinct modes_assignment_repeat units_mm_typed_as_si_warns
                 response_outputs_in_mm frf_peak_sdof sweep_mount_fields
                 optimize_best_yaml_round_trip)
  add_test(NAME mount_cli.${iso_case}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/mount_cli_case.sh
                   $<TARGET_FILE:isolayout_cli> ${PROJECT_SOURCE_DIR} ${iso_case})
  set_tests_properties(mount_cli.${iso_case} PROPERTIES TIMEOUT 30 LABELS cli)
endforeach()
