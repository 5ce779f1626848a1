// A small recording with known values, written with the framework's MCAP writer, that the report
// tests compute their expectations from by hand.
//
// Three robots sampled at t = 0..4 s on "plant.states" beside a ball resting at the origin
// (velocity (1, 0), so inner products are defined) on "plant.ball":
//   t   robot 1            robot 2                    robot 3
//   0   (3, 0)             (0, 3)                     (0, -3)
//   1   (2, 0)             (0.5, 1.0)                 (0, -3)
//   2   (1.5, 0.4)         (1.5, 0.9)   <- 0.5 m apart (0, -2.5)
//   3   (1.25, 0)          (0, 1.4)                   (0, -2)
//   4   (1.2, 0) facing    (0, 1.25) heading -90+5.73 (0, -2)
// Robot 1 heads pi throughout, robot 2 -pi/2 + 0.1, robot 3 +pi/2.
// A decoy "dropout.states" (another TeamStates, robots far away) must not be used.
// "estimator_1.merged": observers 0 at t = 0 (no merge), det 6e-6 at 1, 5.5e-7 at 4;
// "estimator_2.merged": det 1.0 at 1 (another robot's estimator: not the one reported).
// "plant.collisions": one CollisionLog at t = 2 (total 1, robots 1 and 2).
// "plant.obstacles": a disc at (5, 5) of radius 0.5; "plant.boxes": a 2 x 1 m box at (-4, 4)
// turned by 90 degrees (so 1 m along x and 2 m along y), both at t = 0.
// "custom.blob": a channel of a schema cohort does not know (JSON), two messages.
// With `follow` = true: "mode_switch_<i>.mode" say Track at t = 0..2 and Follow with leader 2 at
// t = 3 and 4; "mode_switch_<i>.switches" report the switch at t = 2.5 ("target lost").
#pragma once

#include <string>

namespace cohort::report::testing {

inline constexpr double kHeading2 = -1.5707963267948966 + 0.1;  ///< robot 2's heading [rad]

/// Writes the recording to path.
void write_fixture(const std::string& path, bool follow);

}  // namespace cohort::report::testing
