// Progress through a recording's messages: a bar redrawn in place on a terminal, a plain line
// every tenth otherwise (so logs and CI output stay readable), nothing for small files.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

namespace cohort::report {

class ReadProgress {
 public:
  /// total: messages expected (0: unknown, no output); tty: draw a bar; files with fewer than
  /// `quiet_below` messages show nothing, since they take no noticeable time.
  ReadProgress(std::string label, std::uint64_t total, bool tty, std::FILE* out = stderr,
               std::uint64_t quiet_below = 200000);
  /// Called once per message read.
  void tick() {
    if (++done_ >= next_) advance();
  }
  /// Ends the bar's line.
  void finish();
  /// True when stderr is a terminal (the default for `tty`).
  static bool stderr_is_tty();

 private:
  void advance();
  std::string label_;
  std::uint64_t total_;
  bool tty_;
  std::FILE* out_;
  bool shown_;
  std::uint64_t done_ = 0, next_ = 0;
  int last_percent_ = -1;
};

}  // namespace cohort::report
