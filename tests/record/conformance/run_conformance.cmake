# CTest driver for the @mcap/core conformance test:
#   cmake -DWORK=<dir> -DWRITER=<record_conformance_writer> -DNODE=<node> -DNPM=<npm> -P run_conformance.cmake
# WORK holds package.json, package-lock.json and conformance.mjs (copied from the source tree).
# The pinned packages are installed with `npm ci` the first time (the CI machine starts clean).
if(NOT NODE OR NOT NPM)
  message(FATAL_ERROR "conformance: node and npm are required on PATH (found node='${NODE}', npm='${NPM}')")
endif()
if(NOT EXISTS "${WORK}/node_modules/@mcap/core/package.json" OR NOT EXISTS "${WORK}/node_modules/@foxglove/crc/package.json")
  message(STATUS "installing the pinned npm packages: npm ci in ${WORK}")
  execute_process(COMMAND "${NPM}" ci --no-audit --no-fund --loglevel=error
                  WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  TIMEOUT 240)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "conformance: `npm ci` failed (exit ${rc}) in ${WORK}.\n"
                        "The test needs @mcap/core and @foxglove/crc from the npm registry "
                        "(is https://registry.npmjs.org reachable? proxy settings?).\n${out}${err}")
  endif()
endif()
file(REMOVE_RECURSE "${WORK}/recordings")
execute_process(COMMAND "${WRITER}" "${WORK}/recordings" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "conformance: ${WRITER} failed (exit ${rc})")
endif()
execute_process(COMMAND "${NODE}" "${WORK}/conformance.mjs" "${WORK}/recordings" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "conformance: @mcap/core disagrees with cohort's writer (see above)")
endif()
