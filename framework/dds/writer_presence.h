// WriterPresence: which processes write what a DdsReader reads, from the writers' liveliness.
//
// Every writer belongs to a process, named in its user data (idl_user_data), or by the producer
// of its channel when it carries no name. A process is gone when the last of its writers alive
// here loses its liveliness (killed, hung or cut off: its lease lapsed), and back when one of its
// writers is alive again (the same writer regained, or a restarted process's new one). A writer
// deleted by a process that ends cleanly leaves without making its process gone. Loop thread only;
// no DDS in here, so the rule is tested alone.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace cohort::dds {

class WriterPresence {
 public:
  /// What happened to one writer (of one DDS topic) according to its reader's liveliness status.
  enum class Change {
    Alive,    ///< matched alive, or alive again after losing its liveliness
    Lost,     ///< its liveliness lapsed
    Removed,  ///< unmatched (deleted, or its participant's lease expired)
  };

  /// Receives each line "dds: robot_2 gone (liveliness lost on cohort/vision/2/observation) at
  /// t=12.345 s" or "dds: robot_2 back (alive on ...) at t=...".
  using Note = std::function<void(const std::string& line)>;
  explicit WriterPresence(Note note) : note_(std::move(note)) {}

  /// One change of writer `writer` (an id unique among the reader's writers) of process
  /// `process` on DDS topic `topic`, noticed at run time now_ns [ns].
  void update(std::uint64_t writer, const std::string& process, const std::string& topic, Change change,
              std::int64_t now_ns);

  struct Count {
    std::string process;
    unsigned gone = 0;  ///< times it was seen gone
    unsigned back = 0;  ///< times it came back
  };
  /// Per process that was ever gone, in order of first appearance.
  std::vector<Count> counts() const;

 private:
  struct Process {
    std::set<std::uint64_t> alive;
    bool gone = false;
    Count count;
    std::size_t order = 0;
  };
  Note note_;
  std::map<std::string, Process> processes_;
  std::map<std::uint64_t, std::string> owner_;  // writer -> its process
};

/// The change a reader's liveliness status reports, from its alive and not-alive count changes.
WriterPresence::Change liveliness_change(std::int32_t alive_change, std::int32_t not_alive_change);

}  // namespace cohort::dds
