// Helpers of the split-run tests: the messages of recordings by channel, and the processes a `cohort launch`
// started (found in /proc).
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace cohort::testing {

/// One recorded message: its times and its bytes (CDR).
struct Recorded {
  std::uint64_t log_time = 0;      ///< [ns]
  std::uint64_t publish_time = 0;  ///< [ns]
  std::vector<std::uint8_t> data;
};

/// The channels of recordings: topic -> (schema name, messages in log-time order).
struct Channels {
  std::map<std::string, std::string> schema;
  std::map<std::string, std::vector<Recorded>> messages;
};

/// Every message of the given recordings (a channel in two of them fails the test).
Channels read_channels(const std::vector<std::string>& files);

/// The children of `parent` whose command line holds the words "--process NAME", by NAME.
std::map<std::string, pid_t> processes_of(pid_t parent);

/// Processes whose command line holds every one of `words` as whole words (stray children).
std::vector<pid_t> processes_with(const std::vector<std::string>& words);

}  // namespace cohort::testing
