# Live-server tests. live_test: the parts alone (JSON reader, protocol frames, static files,
# client queue, run control, the live graph's counts, message and schema, seeks) and a
# LiveServer with a real WebSocket client in process.
# live_protocol, live_robust, live_graph and live_replay: Node clients built on Foxglove's own
# packages (pinned in client/) against `cohort run --live` (the protocol, hostile clients, the
# /cohort/graph channel) and `cohort replay --live` (seeks); they need node and npm.
cohort_test(live_test SOURCES live_parts_test.cpp live_graph_test.cpp DEPS cohort_live cohort_ws_client)

find_program(NODE_EXECUTABLE node)
find_program(NPM_EXECUTABLE npm)
set(live_work ${CMAKE_CURRENT_BINARY_DIR}/client)
foreach(f package.json package-lock.json lib.mjs protocol.mjs robust.mjs graph.mjs replay.mjs)
  configure_file(client/${f} ${live_work}/${f} COPYONLY)
endforeach()
foreach(script protocol robust graph replay)
  # Without node or npm the driver fails with a message saying so (never a silent skip).
  add_test(NAME live_${script}
           COMMAND ${CMAKE_COMMAND} -DWORK=${live_work} -DSCRIPT=${script}.mjs -DCOHORT=$<TARGET_FILE:cohort>
                   -DREPO=${PROJECT_SOURCE_DIR} -DNODE=${NODE_EXECUTABLE} -DNPM=${NPM_EXECUTABLE}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_live_test.cmake)
  set_tests_properties(live_${script} PROPERTIES LABELS "no-sanitize;e2e" TIMEOUT 400 RESOURCE_LOCK live_npm)
endforeach()
