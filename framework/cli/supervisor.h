// Running a set of child processes as one (for `cohort launch`): each child's output line by
// line with its name in front, a restart policy per child, and all of them stopped together when
// asked or when one fails. Knows nothing of graphs.
#pragma once

#include <sys/types.h>

#include <atomic>
#include <cstdio>
#include <string>
#include <vector>

namespace cohort {

struct ChildSpec {
  std::string name;               ///< its lines are printed as "[name] line"
  std::vector<std::string> argv;  ///< argv[0] is the program's path
  /// Restarts left when it fails (exits with a status other than 0, or by a signal); negative:
  /// restart every time.
  int restarts = 0;
  /// Serves the others (a recorder): it gets SIGTERM once every other child has ended. Its own
  /// failure counts as any child's.
  bool companion = false;
};

struct SuperviseOptions {
  /// Set from elsewhere (SIGINT, SIGTERM): every child gets SIGTERM.
  const std::atomic<bool>* stop = nullptr;
  /// After a child failed for good: how long the others may take to end by themselves before they
  /// get SIGTERM [s] (processes that notice the loss and report it themselves).
  double settle_s = 0;
  /// After SIGTERM: how long a child may take to end before it gets SIGKILL [s].
  double grace_s = 5;
};

/// How a child ended.
struct ChildEnd {
  std::string name;
  int status = 0;  ///< exit status, or 128 + signal when a signal ended it
  int signal = 0;  ///< the signal that ended it, 0 if it exited
  bool failed() const { return status != 0; }
  /// "exited with status 1", "was killed by signal 9 (SIGKILL)".
  std::string how() const;
};

struct SuperviseResult {
  std::vector<ChildEnd> ends;  ///< how each child ended last, in the order given
  bool failed = false;         ///< a child failed for good (not after a stop was asked)
  std::string first_failure;   ///< the child that failed first, when failed
  bool stopped = false;        ///< a stop was asked (options.stop)
};

/// Starts every child (stdin from /dev/null, each in its own process group, sent SIGTERM if this
/// process dies) and runs until all have ended: copies each child's stdout to `out` and stderr to
/// `err`, each line prefixed "[name] ", prints "launch: NAME exited with status N" (or "was
/// killed by signal N (SIG...)") to `err` when a child fails, restarts it while its policy
/// allows, and otherwise stops the others as SuperviseOptions says. Companions are stopped when
/// the others have ended. Throws std::runtime_error
/// when a pipe or fork fails.
SuperviseResult supervise(const std::vector<ChildSpec>& children, const SuperviseOptions& options,
                          std::FILE* out, std::FILE* err);

}  // namespace cohort
