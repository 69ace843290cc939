# Acceleration transmissibility: SDOF closed form on decoupled layouts,
# resonance peak, low/high-frequency limits, direct complex solve, rigid
# modes, point motion and argument checks.
iso_add_test_program(test_frf
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_frf.c
  CASES
    frf_sdof_closed_form
    frf_resonance_peak
    frf_zero_frequency_exact
    frf_low_frequency_limit
    frf_high_frequency_undamped
    frf_high_frequency_damped
    frf_matches_direct_solve
    frf_rigid_body_modes
    frf_rigid_zero_frequency_is_limit
    frf_point_motion_kinematics
    frf_bad_arguments
    frf_tiny_frequency_is_static_limit
    frf_any_frequency_finite
    frf_undamped_resonance_is_an_error
)
