// The way round a moving leader for a follower whose place is far round it. (19c) is flat at its
// maximum: for P_val < 0 that is straight behind the leader, where a follower feels no sideways
// pull, and where a mate beside the leader holds it from one way round by (19d) while the other
// way starts uphill in (19c) (components/nmpfc/README.md, decision 9). The rule picks one way
// round, the one with no mate or obstacle on it, and keeps it until (19c) alone leads on.
#pragma once

#include "components/nmpfc/scene.h"
#include "components/nmpfc/settings.h"

namespace cohort::nmpfc {

/// A follower this near straight behind the leader may commit to a way round [rad]. In Real 3 robot
/// 2 comes out of the leader's reversal 62 deg off straight behind on the side robot 3 takes:
/// committing there gets it ahead 0.5 s sooner than at 30 deg, where robot 3 has pushed it there.
inline constexpr double kSideOnAngle = 60.0 * kPi / 180.0;
/// The committed way is kept while the place is more than this far round [rad]; nearer, (19c)'s
/// own sideways pull, lambda_2 sin(phi) / D_val, is at least lambda_2 / D_val.
inline constexpr double kSideOffRemaining = 90.0 * kPi / 180.0;
/// Pushed back the other way by more than this, the follower gives the committed way up [rad].
inline constexpr double kSideGiveUp = 60.0 * kPi / 180.0;

/// The signed angle of the robot round the leader from straight behind it, counterclockwise
/// positive, in (-pi, pi] [rad]; 0 when the leader does not move or is at the robot.
double angle_from_behind(const Problem& p);

/// The way round the leader the follower takes: +1 counterclockwise, -1 clockwise, 0 none (then
/// the cost is (19) alone). Only in Follow mode with the leader moving at least
/// c.moving_speed, only for a place more than kSideOffRemaining round (P_val < 0), and only the
/// way whose arc at D_val from the robot to its place has no mate (the leader excepted) within
/// D_M and no obstacle, box or wall edge within d_close_o. committed is the previous step's
/// answer: a new way is chosen only within kSideOnAngle of straight behind; a committed way is
/// kept until the place is less than kSideOffRemaining round or the robot is pushed back more
/// than kSideGiveUp.
int follow_side(const CostSettings& c, const Problem& p, int committed);

}  // namespace cohort::nmpfc
