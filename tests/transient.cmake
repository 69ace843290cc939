# Modal transient integrator (src/core/transient.c): SDOF closed forms for ramps
# and steep ramps (uniform, random, tiny and huge steps), every step length
# on its own, half-sine pulse peaks and O(h^2) convergence, exactness for
# piecewise-linear input, rigid modes, several modes, free decay, edges.
iso_add_test_program(test_transient
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_transient.c
  CASES
    ramp_undamped_uniform
    ramp_damped_uniform
    ramp_nonuniform_random
    ramp_small_steps
    ramp_large_steps
    steep_ramp_uniform
    steep_ramp_nonuniform_random
    steep_ramp_small_and_large_steps
    single_steps_all_theta
    half_sine_residual_undamped
    half_sine_primary_undamped
    piecewise_linear_subdivision_exact
    rigid_mode_ramp_cubic
    rigid_mode_random_input
    multimode_model_matches_sdof
    multimode_hand_modes_match_sdof
    free_decay_envelope
    edges_rest_and_short_records
)
