# The committed results/<study>/ must match what the code produces: the
# design studies listed in results/STUDIES (optimize) and the worked sweeps
# in results/SWEEPS (their summary.md and pictures).
file(STRINGS ${PROJECT_SOURCE_DIR}/results/STUDIES ISO_STUDIES)
foreach(study ${ISO_STUDIES})
  add_test(NAME results.${study}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/results_match.sh $<TARGET_FILE:isolayout_cli>
            ${PROJECT_SOURCE_DIR} ${study})
  set_tests_properties(results.${study} PROPERTIES TIMEOUT 300)
endforeach()
file(STRINGS ${PROJECT_SOURCE_DIR}/results/SWEEPS ISO_SWEEPS)
foreach(sweep ${ISO_SWEEPS})
  add_test(NAME results.${sweep}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/results_match.sh $<TARGET_FILE:isolayout_cli>
            ${PROJECT_SOURCE_DIR} ${sweep} sweep)
  set_tests_properties(results.${sweep} PROPERTIES TIMEOUT 600 LABELS sweep)
endforeach()
# The shipped trade-offs (isolayout pareto): results/PARETO lists
# "STUDY POINTS" a line.
file(STRINGS ${PROJECT_SOURCE_DIR}/results/PARETO ISO_PARETO_STUDIES REGEX "^[^# ]")
foreach(line ${ISO_PARETO_STUDIES})
  string(REGEX MATCH "^[^ ]+" study "${line}")
  string(REGEX REPLACE "^[^ ]+ +" "" points "${line}")
  add_test(NAME results.${study}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/results_match.sh $<TARGET_FILE:isolayout_cli>
            ${PROJECT_SOURCE_DIR} ${study} pareto ${points})
  set_tests_properties(results.${study} PROPERTIES TIMEOUT 300)
endforeach()
