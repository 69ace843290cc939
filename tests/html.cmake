# report.html in a headless chromium (tests/html_check.sh): every shipped
# design study's optimize page, the shipped sweeps' committed pages, one
# `modes --out` and one `response --out` page, and a page whose names try
# to be markup.  Skipped (exit 77, with the reason) only when
# chromium is not installed.
file(STRINGS ${PROJECT_SOURCE_DIR}/results/STUDIES ISO_HTML_STUDIES)
set(ISO_HTML_CASES)
foreach(study ${ISO_HTML_STUDIES})
  list(APPEND ISO_HTML_CASES "${study}=optimize")
endforeach()
file(STRINGS ${PROJECT_SOURCE_DIR}/results/SWEEPS ISO_HTML_SWEEPS)
foreach(sweep ${ISO_HTML_SWEEPS})
  list(APPEND ISO_HTML_CASES "${sweep}=sweep")
endforeach()
file(STRINGS ${PROJECT_SOURCE_DIR}/results/PARETO ISO_HTML_PARETO REGEX "^[^# ]")
foreach(line ${ISO_HTML_PARETO})
  string(REGEX MATCH "^[^ ]+" study "${line}")
  list(APPEND ISO_HTML_CASES "${study}=pareto")
endforeach()
list(APPEND ISO_HTML_CASES "avionics_box_si=modes" "avionics_environments=response"
     "hostile_names=hostile" "no_damping=nodamp")
foreach(c ${ISO_HTML_CASES})
  string(REPLACE "=" ";" c "${c}")
  list(GET c 0 study)
  list(GET c 1 kind)
  set(name html.${study})
  if(kind STREQUAL "modes" OR kind STREQUAL "response")
    set(name html.${kind}_${study})
  endif()
  add_test(NAME ${name}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/html_check.sh $<TARGET_FILE:isolayout_cli>
            ${PROJECT_SOURCE_DIR} ${study} ${kind})
  set_tests_properties(${name} PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77 LABELS html)
endforeach()
