# Bad problem files (tests/inputs/, see iso_add_input_cases).
iso_add_input_cases(inputs 30)
# Refusing 2 Mi YAML nodes (ISO_PROBLEM_MAX_NODES) takes seconds even in a
# Release build, and several times that under the sanitizers: run it alone
# with a longer limit for each of its two runs.
set_tests_properties(inputs.too_many_nodes PROPERTIES TIMEOUT 120 RUN_SERIAL ON
                     ENVIRONMENT ISO_CASE_TIMEOUT=55)
