// The cooperative target estimator: fuses the team's observations of the target into one
// position-velocity estimate with a constant-velocity filter.
//
// Each step takes the observations that are new since the last step (own and mates'). Every one
// is gated against the prediction (squared Mahalanobis distance <= gate) so that a single wild
// observation is ignored. Then, in mode BestBall, the accepted observation with the smallest
// covariance determinant updates the filter, as the paper's real robots chose their "best ball";
// in mode Fused all accepted observations update it (sequential Kalman updates, the same as one
// update with the Smith-Cheeseman merge when the observations are independent).
//
// Recovery: when only rejected observations arrive for `reinit_after`, the target moved in a way
// the filter did not expect (teleported, or the filter started from a wild observation): it
// restarts from the best recent observation. The target counts as visible while some observation
// was accepted within `lost_timeout`.
#pragma once

#include <limits>
#include <vector>

#include "components/estimator/cv_filter.h"

namespace cohort::estimation {

/// One robot's observation of the target in the world frame.
struct Measurement {
  int robot = 0;              ///< observer
  Vec2 z = Vec2::Zero();      ///< position [m]
  Mat2 r = Mat2::Identity();  ///< covariance [m^2]
};

enum class Mode { BestBall, Fused };

struct TrackerSettings {
  Mode mode = Mode::Fused;
  double gate = 16.0;                ///< squared Mahalanobis distance an observation must not exceed
  double accel_noise = 1.0;          ///< q, spectral density of the target's acceleration [m^2/s^3]
  double velocity_decay = 0.0;       ///< assumed velocity decay rate (rolling friction) [1/s]
  double initial_speed_sigma = 1.0;  ///< velocity uncertainty at the first observation [m/s]
  double min_variance = 1e-6;        ///< floor added to every observation covariance [m^2]
  double lost_timeout = 1.0;         ///< not visible after this long without an accepted observation [s]
  double reinit_after = 0.5;         ///< restart after this long of rejected observations only [s]
};

/// The estimate after a step.
struct TrackerOutput {
  bool initialized = false;                                          ///< some observation was ever accepted
  bool visible = false;                                              ///< accepted within lost_timeout
  Vec2 position = Vec2::Zero();                                      ///< [m]
  Vec2 velocity = Vec2::Zero();                                      ///< [m/s]
  Mat2 covariance = Mat2::Zero();                                    ///< position covariance [m^2]
  double time_since_seen = std::numeric_limits<double>::infinity();  ///< [s]
  int fused = 0;           ///< observations that updated the filter this step
  int accepted = 0;        ///< observations that passed the gate this step (those merged below)
  int rejected = 0;        ///< observations gated out this step
  bool restarted = false;  ///< the filter restarted this step
  /// Sigma_Merged of this step's accepted observations: (sum R_i^-1)^-1 [m^2], zero if none.
  Mat2 merged = Mat2::Zero();
};

class TargetTracker {
 public:
  explicit TargetTracker(TrackerSettings s = {}) : s_(s) {}
  /// Predicts to time t [s] and takes the observations that are new at t.
  const TrackerOutput& step(double t, const std::vector<Measurement>& fresh);
  const TrackerOutput& output() const { return out_; }
  const TrackerSettings& settings() const { return s_; }

 private:
  void restart(const Measurement& m);
  /// Gates `fresh` against the prediction (the seed always passes): the indices accepted; the
  /// rest go to rejected_.
  std::vector<std::size_t> gate(const std::vector<Measurement>& fresh, std::size_t seed);
  /// Updates the filter with the accepted observations (BestBall: the most certain one) at t [s].
  void fuse(double t, const std::vector<Measurement>& fresh, const std::vector<std::size_t>& accepted,
            std::size_t seed);
  /// Only rejected observations: after reinit_after [s] of them, restarts from the most certain.
  void recover(double t);
  TrackerSettings s_;
  CvFilter f_;
  TrackerOutput out_;
  double t_ = 0;                       // time of the filter [s]
  double last_accept_ = -1;            // [s], -1: never
  double first_reject_ = -1;           // start of the current run of rejections [s], -1: none
  std::vector<Measurement> rejected_;  // scratch
};

/// Sigma_Merged of independent covariances: (sum C_i^-1)^-1 [m^2] (Smith and Cheeseman).
Mat2 merge_covariances(const std::vector<Mat2>& covs);

}  // namespace cohort::estimation
