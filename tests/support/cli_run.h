// Running the `cohort` binary from end-to-end tests: exit code, stdout and stderr of one call.
#pragma once

#include <string>

namespace cohort::testing {

struct CliResult {
  int code = -1;    ///< exit code, -1 if it did not exit normally
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

/// Path of the built `cohort` binary.
std::string cohort_binary();

/// Runs `cohort ARGS` (shell words) in the current directory.
CliResult run_cohort(const std::string& args);

/// Runs `cohort ARGS` (shell words) in `dir`, so paths in ARGS may be relative to it.
CliResult run_cohort_in(const std::string& dir, const std::string& args);

/// A fresh path in the test's temporary directory, unique to this process (ctest runs tests in
/// parallel processes): TempDir/<prefix>_<pid>_<name>.
std::string scratch_path(const std::string& prefix, const std::string& name);

/// The whole content of a file ("" if it cannot be read).
std::string read_file(const std::string& path);

}  // namespace cohort::testing
