# The environment picture (iso_plot_environment): every kind writes a
# complete, reproducible SVG; I/O failures leave no file or temporary;
# awkward values (zero, negative, NaN on log axes, one or no point, many
# isolators) still draw; nothing is printed.
iso_add_test_program(test_plot_env
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_plot_env.c
  CASES
    plot_env_psd
    plot_env_sine
    plot_env_static
    plot_env_half_sine
    plot_env_awkward_values
    plot_env_many_isolators
    plot_env_io_errors
    plot_env_bad_arguments
    plot_env_quiet
)
