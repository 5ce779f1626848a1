// Progress of a simulated run: a bar on a terminal, a plain line every tenth otherwise.
#pragma once

#include <cstdio>

namespace cohort {

class Progress {
 public:
  /// total_s: simulated seconds the run will reach (0: unknown); tty: draw a bar.
  Progress(double total_s, bool tty, std::FILE* out = stderr) : total_(total_s), tty_(tty), out_(out) {}
  /// Called while running with simulated and wall seconds so far.
  void update(double sim_s, double wall_s);
  /// Ends the bar's line.
  void finish(double sim_s, double wall_s);

 private:
  void draw(double sim_s, double wall_s);
  double total_;
  bool tty_;
  std::FILE* out_;
  int next_tenth_ = 1;
  double last_line_wall_ = 0;
  bool drawn_ = false;
};

}  // namespace cohort
