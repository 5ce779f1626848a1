// The paper's distances D_M and d_close were chosen for three robots on the 1.2 m circle, whose
// neighbours stand 2.08 m apart. A larger team stands closer: ten robots on that circle are
// 0.74 m apart, inside both, so a full ring costs and the last robots are shut out. These scale
// them with the team's size. A team larger than the paper's takes D_M from its ring; up to three
// keep the paper's values on its circle. A pair is the one team whose best (18a) is not evenly
// spread: it is left to the spread term.
#pragma once

#include "components/nmpfc/settings.h"

namespace cohort::nmpfc {

/// The paper's team: teams up to this size keep the configured D_M where it is the shorter. Four
/// robots with the paper's 1.5 m (their spacing is 1.70 m) are left uneven: the spread term and
/// (18a) do not hold them at 90 deg (2 of 10 random starts 18.8 and 19.4 deg off; with 1.61 m at
/// most 11.2) [1].
inline constexpr int kPaperTeam = 3;

/// D_M's share of the ring spacing: neighbours evenly spread stand a little beyond it. At the
/// whole spacing a ring that turns need not stop (kinematic loop, 10 robots: 7 of 8 random starts
/// still turn at 0.05-0.18 m/s after 25 s, each robot's predicted follower reaching D_M the moment
/// it stops); at 0.9 the slack between D_M and the spacing gathers in one gap (whole system, 10
/// robots: up to 21 deg off 36 deg, at 0.95 12 deg) [1].
inline constexpr double kMateShare = 0.95;

/// The close zone's share of the ring spacing: it starts this far inside the spacing, so
/// neighbours evenly spread never reach it [1].
inline constexpr double kCloseShare = 0.85;

/// A pair's spread weight, in lambda_spread: for two robots (18a) is best with their lines of sight
/// at right angles, evenly spread is opposite; with (18a) off and lambda_spread alone the rest
/// term's exact penalty stops them 2-13 deg short of opposite, with 3 lambda_spread 0-4 deg [1].
inline constexpr double kPairSpread = 3;

/// The distance between neighbours of n robots spread evenly on a circle of radius d_val:
/// 2 d_val sin(pi / n) [m]; 0 for n < 2 (no neighbour).
double ring_spacing(int n, double d_val);

/// The cost settings for a team of n robots, the robot itself included: D_M kMateShare of the ring
/// spacing at D_val (up to kPaperTeam robots: the configured D_M where that is shorter), the close
/// zone no wider than kCloseShare of it; for a pair, (18a) off and the spread term kPairSpread times as
/// heavy. Distances unchanged for n < 2 and for D_val = 0 (no ring).
CostSettings for_team(const CostSettings& c, int n);

}  // namespace cohort::nmpfc
