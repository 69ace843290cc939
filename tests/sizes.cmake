# Issue 12: a reader takes in a file or a function at once.  `sizes` lists
# every file of src/ over 800 lines and every function over 80
# (scripts/check-size.sh; an exception says why in a "size:" comment), and
# fails on any; `sizes_scanner` checks the scanner on files whose sizes are
# known by construction.
add_test(NAME sizes COMMAND sh ${PROJECT_SOURCE_DIR}/scripts/check-size.sh)
add_test(NAME sizes_scanner
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/size_check_case.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(sizes sizes_scanner PROPERTIES TIMEOUT 60 LABELS sizes)
