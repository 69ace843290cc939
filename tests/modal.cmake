# Modal solution: seed examples (Appendix A and B), identities on random
# layouts, invariance, closed-form layouts, rigid-body modes, errors and
# workspace reuse.
iso_add_test_program(test_modal
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_modal.c
  CASES
    seed_example1_printed_tables_consistent
    seed_example2_printed_tables_consistent
    seed_example1_mass_matrix
    seed_example1_stiffness_matrix
    seed_example1_frequencies
    seed_example1_mode_shapes
    seed_example2_mass_matrix
    seed_example2_stiffness_matrix
    seed_example2_frequencies
    seed_example2_mode_shapes
    identities_random_si
    identities_random_inlbf
    identities_repeated_eigenvalues
    modes_residual_detects_perturbation
    set_field_matches_rebuild
    stiffness_matches_kinematics
    rotation_invariance
    rotation_about_z_invariance
    translation_invariance
    rotation_90_swaps_stiffness
    analytic_four_springs_decoupled
    analytic_four_springs_below_cg
    analytic_bounce_frequency_inlbf
    rigid_single_isolator
    rigid_isolators_on_a_line
    rigid_zero_stiffness_direction
    rigid_vertical_springs_only
    rigid_all_zero_stiffness
    solve_matrices_indefinite_mass
    solve_matrices_nonfinite
    setters_refuse_bad_mass
    workspace_reuse_bit_identical
    scaled_units_no_rigid_modes
    out_of_scale_is_erange_not_rigid
    denormal_and_overflow_refused
    outputs_finite_fuzz
    inertia_checks_scale_free
)
