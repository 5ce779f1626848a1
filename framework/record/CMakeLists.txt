# cohort_record: MCAP writer, reader and the background recorder. Outside libraries: zstd and lz4
# (chunk compression).
find_package(zstd REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)

cohort_library(cohort_record
               SOURCES crc32.cpp byte_buffer.cpp compression.cpp mcap_writer.cpp file_source.cpp
                       mcap_records.cpp mcap_reader.cpp mcap_scan.cpp message_cursor.cpp byte_ring.cpp recorder.cpp
                       run_metadata.cpp run_recording.cpp mcap_merge.cpp replay_source.cpp open_or_report.cpp
               DEPS cohort_core Threads::Threads
               PRIVATE_DEPS zstd::libzstd_shared PkgConfig::LZ4)
target_compile_definitions(cohort_record PRIVATE COHORT_VERSION="${PROJECT_VERSION}")
