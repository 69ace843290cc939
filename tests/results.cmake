# The committed results/<study>/ must match what the code produces.
file(STRINGS ${PROJECT_SOURCE_DIR}/results/STUDIES ISO_STUDIES)
foreach(study ${ISO_STUDIES})
  add_test(NAME results.${study}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/results_match.sh $<TARGET_FILE:isolayout_cli>
            ${PROJECT_SOURCE_DIR} ${study})
  set_tests_properties(results.${study} PROPERTIES TIMEOUT 300)
endforeach()
