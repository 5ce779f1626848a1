// Opening a recording for a command (cohort replay, rerun, info, check, export, metrics, plot),
// with the errors and warnings people see.
#pragma once

#include <cstdio>
#include <string>

#include "framework/record/mcap_reader.h"

namespace cohort::record {

/// Opens `path` into `reader`. On failure prints "cohort CMD: error: ..." to err and returns
/// false (a missing file, an empty one, one that is not MCAP); a damaged recording opens and
/// its issues are printed as warnings.
bool open_recording(McapReader& reader, const std::string& path, const char* command, std::FILE* err);

/// Prints issues found while reading messages that open() had not reported yet (bad chunks).
void report_new_issues(const McapReader& reader, const std::string& path, std::size_t already_reported,
                       std::FILE* err);

}  // namespace cohort::record
