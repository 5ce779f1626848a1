#include "tools/report/read_progress.h"

#include <unistd.h>

#include <algorithm>

namespace cohort::report {

ReadProgress::ReadProgress(std::string label, std::uint64_t total, bool tty, std::FILE* out,
                           std::uint64_t quiet_below)
    : label_(std::move(label)),
      total_(total),
      tty_(tty),
      out_(out),
      shown_(total > 0 && total >= quiet_below) {
  next_ = shown_ ? std::max<std::uint64_t>(1, total_ / 100) : ~std::uint64_t{0};
}

bool ReadProgress::stderr_is_tty() {
  return ::isatty(STDERR_FILENO) == 1;
}

void ReadProgress::advance() {
  const int percent = static_cast<int>(std::min<std::uint64_t>(100, done_ * 100 / total_));
  next_ = done_ + std::max<std::uint64_t>(1, total_ / 100);
  if (percent == last_percent_) return;
  if (tty_) {
    constexpr int kWidth = 30;
    const int filled = percent * kWidth / 100;
    std::fprintf(out_, "\r%s [%.*s%*s] %3d%%", label_.c_str(), filled, "##############################",
                 kWidth - filled, "", percent);
    std::fflush(out_);
  } else if (percent / 10 != last_percent_ / 10 && percent > 0) {
    std::fprintf(out_, "%s: %d%% (%llu of %llu messages)\n", label_.c_str(), percent / 10 * 10,
                 static_cast<unsigned long long>(done_), static_cast<unsigned long long>(total_));
  }
  last_percent_ = percent;
}

void ReadProgress::finish() {
  if (shown_ && tty_ && last_percent_ >= 0) std::fprintf(out_, "\n");
  shown_ = false;
  next_ = ~std::uint64_t{0};
}

}  // namespace cohort::report
