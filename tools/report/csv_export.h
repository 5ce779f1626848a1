// `cohort export --format csv`: one CSV file per channel of a recording.
//
// Columns: log_time_s (the message's log time [s]) first, then the message's fields flattened as
// MsgType::flatten names them ("pose.x", "robots.0.id"). A bounded sequence contributes columns
// for as many elements as the longest message of the channel holds; shorter messages leave the
// rest empty. Channels whose schema is none of the message types given (or not CDR) are exported
// as log_time_s, data_hex with a warning, so nothing recorded is silently dropped.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "framework/record/mcap_reader.h"
#include "tools/report/known_types.h"

namespace cohort::report {

struct CsvFile {
  std::string topic;
  std::string path;               ///< the file written
  std::uint64_t rows = 0;         ///< messages written
  bool decoded = true;            ///< false: written as hex bytes
  std::uint64_t undecodable = 0;  ///< messages skipped because their bytes did not decode
};

struct ExportResult {
  std::vector<CsvFile> files;
  std::vector<std::string> warnings;  ///< for people, one line each
};

/// The file name of a topic's CSV: unsafe characters replaced by '_' ("plant.states.csv").
std::string csv_file_name(const std::string& topic);

/// Writes one CSV per channel of `reader` into `dir` (created if missing), decoding the channels
/// whose schema names one of `types`. False with `error` set when the directory or a file cannot
/// be written. Progress is drawn on `err` for long files.
bool export_csv(record::McapReader& reader, const MsgTypes& types, const std::string& dir,
                ExportResult& result, std::string& error, bool tty_progress, std::FILE* err);

}  // namespace cohort::report
