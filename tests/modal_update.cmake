# Solves near a nominal layout (modal_update.c): agreement with the LAPACK
# solve on perturbed random layouts, identities, the zero change, repeated
# and close roots, every fallback, arguments, stiffness far from unit scale,
# and the baseline and AVX2 builds of the solve giving the same bits.
iso_add_test_program(test_modal_update
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_modal_update.c
  CASES
    near_matches_lapack_random_si
    near_matches_lapack_random_inlbf
    near_matches_lapack_mass_perturbed
    near_zero_perturbation_gives_nominal
    near_repeated_roots_take_fallback
    near_close_roots_fall_back_or_agree
    near_fallback_reasons
    near_arguments_checked
    near_repeatable_and_aliasing
    near_scaled_stiffness
    near_dispatch_bit_identical
)
