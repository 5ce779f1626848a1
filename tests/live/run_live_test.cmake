# CTest driver for the live-server tests run by Node:
#   cmake -DWORK=<dir> -DSCRIPT=<protocol.mjs|robust.mjs> -DCOHORT=<cohort> -DREPO=<source dir>
#         -DNODE=<node> -DNPM=<npm> -P run_live_test.cmake
# WORK holds package.json, package-lock.json and the scripts (copied from the source tree). The
# pinned packages are installed with `npm ci` the first time (the CI machine starts clean).
if(NOT NODE OR NOT NPM)
  message(FATAL_ERROR "live: node and npm are required on PATH (found node='${NODE}', npm='${NPM}')")
endif()
if(NOT EXISTS "${WORK}/node_modules/@foxglove/ws-protocol/package.json"
   OR NOT EXISTS "${WORK}/node_modules/@foxglove/omgidl-serialization/package.json"
   OR NOT EXISTS "${WORK}/node_modules/ws/package.json")
  message(STATUS "installing the pinned npm packages: npm ci in ${WORK}")
  execute_process(COMMAND "${NPM}" ci --no-audit --no-fund --loglevel=error
                  WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  TIMEOUT 240)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "live: `npm ci` failed (exit ${rc}) in ${WORK}.\n"
                        "The test needs @foxglove/ws-protocol, @foxglove/omgidl-parser, "
                        "@foxglove/omgidl-serialization and ws from the npm registry "
                        "(is https://registry.npmjs.org reachable? proxy settings?).\n${out}${err}")
  endif()
endif()
get_filename_component(name "${SCRIPT}" NAME_WE)
execute_process(COMMAND "${NODE}" "${WORK}/${SCRIPT}" "${COHORT}" "${REPO}" "${WORK}/out_${name}" RESULT_VARIABLE rc
                TIMEOUT 180)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "live: ${SCRIPT} failed (exit ${rc}; see above)")
endif()
