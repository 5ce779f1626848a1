# CTest driver for the tests of the live page:
#   cmake -DSCRIPT=<page|control|metrics|seek|model.mjs> -DCOHORT=<cohort> -DREPO=<source dir> -DWEB=<built page>
#         -DNPM_DIR=<npm ci of web/> -DOUT=<artifacts> -DNODE=<node> [-DBROWSER=OFF] -P run_web_test.cmake
# The build installs the packages (web/CMakeLists.txt); this checks that everything the test
# needs is there and says what is missing. BROWSER=OFF: a script that needs node alone.
set(chromium /usr/bin/chromium)
if(NOT NODE)
  message(FATAL_ERROR "web: node is required (not found when CMake configured; install nodejs and npm, "
                      "then reconfigure)")
endif()
if(DEFINED BROWSER AND NOT BROWSER)
  # node alone
elseif(NOT EXISTS "${WEB}/index.html" OR NOT EXISTS "${WEB}/app.js")
  message(FATAL_ERROR "web: the live page is not built in ${WEB} (build the `web` target; it needs node and npm)")
elseif(NOT EXISTS "${NPM_DIR}/node_modules/playwright-core/package.json")
  message(FATAL_ERROR "web: playwright-core is not installed in ${NPM_DIR} (the `web` target's npm ci installs it)")
elseif(NOT EXISTS "${chromium}")
  message(FATAL_ERROR "web: ${chromium} is missing: install Debian's chromium package (make deps does)")
endif()
execute_process(COMMAND "${NODE}" "${SCRIPT}" "${COHORT}" "${REPO}" "${WEB}" "${OUT}" RESULT_VARIABLE rc TIMEOUT 280)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "web: ${SCRIPT} failed (exit ${rc}; see above)")
endif()
