#include "framework/cli/progress.h"

#include <algorithm>

namespace cohort {

void Progress::draw(double sim_s, double wall_s) {
  const double frac = total_ > 0 ? std::clamp(sim_s / total_, 0.0, 1.0) : 0.0;
  const int width = 30, filled = static_cast<int>(frac * width + 0.5);
  char bar[width + 1];
  for (int i = 0; i < width; ++i) bar[i] = i < filled ? '#' : '-';
  bar[width] = '\0';
  const double speed = wall_s > 0 ? sim_s / wall_s : 0;
  std::fprintf(out_, "\r[%s] %7.2f / %.2f s sim  x%.1f real time ", bar, sim_s, total_, speed);
  std::fflush(out_);
  drawn_ = true;
}

void Progress::update(double sim_s, double wall_s) {
  if (tty_) {
    draw(sim_s, wall_s);
    return;
  }
  // Plain lines for logs: one per tenth of the run, at most one a second, so short runs stay quiet.
  if (total_ <= 0 || sim_s < total_ * next_tenth_ / 10.0) return;
  while (next_tenth_ <= 10 && sim_s >= total_ * next_tenth_ / 10.0) ++next_tenth_;
  if (wall_s - last_line_wall_ < 1.0) return;
  last_line_wall_ = wall_s;
  std::fprintf(out_, "progress: %.2f / %.2f s simulated (x%.1f real time)\n", sim_s, total_,
               wall_s > 0 ? sim_s / wall_s : 0.0);
}

void Progress::finish(double sim_s, double wall_s) {
  if (tty_) {
    draw(sim_s, wall_s);
    if (drawn_) std::fputc('\n', out_);
  }
}

}  // namespace cohort
