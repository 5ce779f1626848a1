// Per-robot time series of a recorded run, each robot measured against what it was told to
// watch at that instant: the target (ball truth, or the robot's own estimate when the recording
// has no ball truth) in mode Track, its leader in mode Follow. The leader itself, and a robot
// whose target is absent, have no sample at that instant.
#pragma once

#include <vector>

#include "components/metrics/formation_metrics.h"
#include "tools/report/run_data.h"

namespace cohort::report {

struct RobotTrack {
  int id = 0;
  std::vector<double> t;            ///< times of the TeamStates samples holding the robot [s]
  std::vector<metrics::Pose> pose;  ///< its pose then
  std::vector<double> speed;        ///< its speed then [m/s]
  metrics::Series distance;         ///< to target or leader [m]
  metrics::Series facing_error;     ///< [rad]
  metrics::Series inner_product;    ///< P~ . V~ of (18d)
  msgs::FormationMode final_mode = msgs::FormationMode::Track;
  int final_leader = 0;  ///< leader in the final mode (Follow)
};

struct FormationSeries {
  std::vector<RobotTrack> robots;            ///< by id
  metrics::Series min_pair_distance;         ///< [m], per TeamStates sample with two robots or more
  metrics::Series merged_det;                ///< det Sigma_Merged of steps that merged something [m^4]
  int merged_robot = 0;                      ///< whose estimator merged_det is from (0: none)
  std::vector<Timed<msgs::Vec2>> ball_path;  ///< the ball while present [m]
  double last_frame_t = 0;                   ///< time of the last TeamStates sample [s]
  bool has_frames = false;
};

/// The series of `run`; inner products are zero for targets slower than min_speed [m/s].
FormationSeries formation_series(const RunData& run, double min_speed = 0.05);

}  // namespace cohort::report
