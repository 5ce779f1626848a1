#include "tools/report/number_text.h"

#include <charconv>
#include <cmath>

namespace cohort::report {

std::string number_text(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string json_number(double v) {
  return std::isfinite(v) ? number_text(v) : "null";
}

}  // namespace cohort::report
