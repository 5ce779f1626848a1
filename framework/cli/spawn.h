// Starting one child process with its stdout and stderr on pipes (for the supervisor).
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace cohort {

struct Spawned {
  pid_t pid = -1;
  int out = -1;  ///< read end of the child's stdout (non-blocking, close-on-exec)
  int err = -1;  ///< read end of the child's stderr (non-blocking, close-on-exec)
};

/// Starts argv[0] (a path) with `argv`: stdin from /dev/null, in a process group of its own (so a
/// terminal's Ctrl-C reaches only the supervisor, which forwards it), and sent SIGTERM when this
/// process dies. Throws std::runtime_error when a pipe or fork fails; a program that cannot be
/// executed exits with status 127 after saying so on its stderr.
Spawned spawn(const std::vector<std::string>& argv);

}  // namespace cohort
