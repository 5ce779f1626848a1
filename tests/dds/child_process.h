// A child process for end-to-end tests, killed and reaped on every path (RAII), with its stdout
// and stderr in files.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace cohort::testing {

class ChildProcess {
 public:
  /// Starts argv[0] (a path) with `argv`, adding `env` (NAME, value) to the environment, stdout
  /// to out_path and stderr to err_path. Throws std::runtime_error when fork fails.
  ChildProcess(const std::vector<std::string>& argv, const std::string& out_path, const std::string& err_path,
               const std::vector<std::pair<std::string, std::string>>& env = {});
  /// Kills (SIGKILL) and reaps the process if it is still running.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// Waits for the exit at most `timeout`: its exit status, 128 + signal when a signal ended it,
  /// or -1 when it was still running (it is then killed).
  int wait(std::chrono::milliseconds timeout);
  /// Sends `signal` to the process.
  void signal(int signal);
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  int status_ = -1;
};

/// A DDS domain id for this test process (ctest runs tests in parallel processes), 1-230, that no
/// other test process running now holds: the first free one from the pid on, held by an exclusive
/// lock on /tmp/cohort_test_domains/<id>.lock until this process ends. (From the pid alone, two
/// concurrent tests sometimes shared a domain and saw each other's processes.)
unsigned test_domain();

}  // namespace cohort::testing
