# The design search (src/search/optimize.c): known analytic optima, determinism,
# the stop flag, degenerate layouts and the NLopt algorithms by name.
set(ISO_OPTIMIZE_CASES
  known_bounce_target
  known_rocking_position
  known_compromise
  known_upper_bound
  determinism_auto
  determinism_isres
  determinism_cobyla
  seed_matters
  stop_flag_auto
  stop_flag_bobyqa
  stop_flag_isres
  stop_flag_mlsl
  objective_margin_centres_the_band
  objective_frequency_at_the_band_edge
  auto_seed_changes_the_sample
  auto_ends_inside_the_goals
  degenerate_mma
  degenerate_slsqp
  degenerate_auto
  degenerate_all_rejected
  alg_bobyqa
  alg_cobyla
  alg_mma
  alg_isres
  alg_mlsl_lds
  alg_auglag
  alg_unknown
  objective_hard_weight
  large_budget
)
iso_add_test_program(test_optimize SOURCES test_optimize.c CASES ${ISO_OPTIMIZE_CASES})
foreach(c ${ISO_OPTIMIZE_CASES})
  set_tests_properties(test_optimize.${c} PROPERTIES TIMEOUT 60 LABELS optimize)
endforeach()
