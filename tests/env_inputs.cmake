# Bad environments sections, time-history CSVs and isolator limits
# (tests/env_inputs/, see iso_add_input_cases).
iso_add_input_cases(env_inputs 60)
