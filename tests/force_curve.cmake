# The total force into the structure over frequency (src/core/force_curve.c),
# the panel under the accelerations in the sine and psd environment pictures:
# the largest magnitude of a harmonic force vector, the SDOF transmissibility
# of a symmetric layout, in-phase forces without damping, and the analysis's
# own transmitted forces.
iso_add_test_program(test_force_curve
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_force_curve.c
  CASES
    force_peak_in_phase_and_circle
    force_peak_random_sampled
    force_sdof_base_and_load
    force_undamped_in_phase
    force_matches_analysis
    force_bad_arguments
    force_panel_drawn
)
