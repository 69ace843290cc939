# Bad design sections (tests/design_inputs/, see iso_add_input_cases).
iso_add_input_cases(design_inputs 60)
