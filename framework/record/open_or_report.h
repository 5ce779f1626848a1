// Opening a recording for a `cohort` command, with the error or warnings people see: one wording
// for every command that reads a recording.
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>

#include "framework/record/mcap_reader.h"

namespace cohort::record {

/// Opens the recording at `path` into `reader` for `cohort COMMAND`. When it cannot be read (no
/// such file, a directory, an empty file, one that is not MCAP) prints "cohort COMMAND: error:
/// ..." on `err` and returns false. A damaged recording opens: its issues are printed as
/// "warning: PATH: ..." lines.
bool open_or_report(const std::string& path, McapReader& reader, const std::string& command,
                    std::FILE* err = stderr);

/// Prints the reader's issues from the `from`-th on as open_or_report() does: those found while
/// reading messages after it opened (bad chunks), with `from` the count of issues() then.
void report_issues(const McapReader& reader, std::size_t from, std::FILE* err = stderr);

}  // namespace cohort::record
