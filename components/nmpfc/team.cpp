#include "components/nmpfc/team.h"

#include <algorithm>
#include <cmath>

#include "components/nmpfc/geometry.h"

namespace cohort::nmpfc {

double ring_spacing(int n, double d_val) {
  if (n < 2) return 0;
  return 2.0 * d_val * std::sin(kPi / n);
}

CostSettings for_team(const CostSettings& c, int n) {
  CostSettings out = c;
  if (n == 2) {
    out.w.a = 0;
    out.w.spread *= kPairSpread;
  }
  const double spacing = ring_spacing(n, c.d_val);
  if (spacing <= 0) return out;
  out.d_m = n > kPaperTeam ? kMateShare * spacing : std::min(c.d_m, kMateShare * spacing);
  out.d_close = std::min(c.d_close, kCloseShare * spacing);
  return out;
}

}  // namespace cohort::nmpfc
