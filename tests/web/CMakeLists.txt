# Tests of the live page (web/). web_page, web_control, web_metrics and web_seek run Debian's
# headless Chromium, driven by playwright-core (pinned in web/package-lock.json, installed with
# the page's packages), against `cohort run --live` and `cohort replay --live`; web_model runs
# the page's models in Node alone. The scripts run from the page's npm folder so that they find
# playwright-core; screenshots go to ${CMAKE_CURRENT_BINARY_DIR}/artifacts.
# Without node, npm, the built page or /usr/bin/chromium the driver fails saying which.
set(web_scripts ${COHORT_WEB_NPM}/tests)
foreach(f lib.mjs model.mjs page.mjs control.mjs metrics.mjs seek.mjs)
  configure_file(${f} ${web_scripts}/${f} COPYONLY)
endforeach()
foreach(script page control metrics seek)
  add_test(NAME web_${script}
           COMMAND ${CMAKE_COMMAND} -DSCRIPT=${web_scripts}/${script}.mjs -DCOHORT=$<TARGET_FILE:cohort>
                   -DREPO=${PROJECT_SOURCE_DIR} -DWEB=${COHORT_WEB_DIR} -DNPM_DIR=${COHORT_WEB_NPM}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/artifacts -DNODE=${NODE_EXECUTABLE}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_web_test.cmake)
  # One browser at a time: two cores, and each test runs the demo at real time beside it.
  set_tests_properties(web_${script} PROPERTIES LABELS "no-sanitize;e2e" TIMEOUT 300 RESOURCE_LOCK web_browser)
endforeach()
set_tests_properties(web_seek PROPERTIES SKIP_REGULAR_EXPRESSION "web_seek: skipped:")
# The page's graph model and formation series in Node alone (no browser, no cohort).
add_test(NAME web_model
         COMMAND ${CMAKE_COMMAND} -DSCRIPT=${web_scripts}/model.mjs -DCOHORT=$<TARGET_FILE:cohort>
                 -DREPO=${PROJECT_SOURCE_DIR} -DWEB=${COHORT_WEB_DIR} -DNPM_DIR=${COHORT_WEB_NPM}
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/artifacts -DNODE=${NODE_EXECUTABLE} -DBROWSER=OFF
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_web_test.cmake)
set_tests_properties(web_model PROPERTIES LABELS "unit;no-sanitize" TIMEOUT 60)
