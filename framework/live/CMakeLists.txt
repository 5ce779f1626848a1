# cohort_live: the live server (HTTP + WebSocket, foxglove.websocket.v1). The only folder that
# includes websocketpp and asio; asio is used standalone (without ASIO_STANDALONE websocketpp
# silently takes Boost.Asio, whose headers are on the machine too). websocketpp needs C++17.
find_package(websocketpp REQUIRED)
cohort_library(cohort_live
               SOURCES json_value.cpp json_writer.cpp protocol.cpp run_control.cpp topic_counts.cpp live_feed.cpp static_files.cpp
                       client_queue.cpp graph_info.cpp graph_schema.cpp graph_json.cpp run_snapshot.cpp
                       live_server.cpp live_session.cpp executor_feed.cpp
               DEPS cohort_core cohort_exec Threads::Threads
               PRIVATE_DEPS websocketpp::websocketpp)
target_compile_definitions(cohort_live PRIVATE ASIO_STANDALONE)
