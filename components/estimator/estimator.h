// estimator: one robot's cooperative target estimator as a component (see target_tracker.h).
//
// Inputs: its own camera's observation, its mates' observations (any number of connections;
// a mate that never publishes or falls silent is simply left out), and optionally the team's
// states (a mate missing from them is left out too). Only observations that are new since the
// previous step and younger than max_age count.
#pragma once

#include <cstdint>
#include <vector>

#include "components/estimator/target_tracker.h"
#include "components/msgs/merged.h"
#include "components/msgs/robot.h"
#include "components/msgs/target.h"
#include "framework/core/context.h"

namespace cohort {

struct EstimatorState {
  estimation::TargetTracker tracker;
  std::vector<std::uint64_t> seen_seq;         ///< per source (own first, then mates): last seq used
  std::vector<estimation::Measurement> fresh;  ///< scratch
};

class Estimator : public Component {
 public:
  explicit Estimator(Builder& b);
  void step(Context& ctx) const override;

 private:
  bool take(Context& ctx, const Sample<msgs::Observation>& s, std::uint64_t& seen,
            const msgs::TeamStates* team, bool mate, std::vector<estimation::Measurement>& out) const;

  InputPort<msgs::Observation> own_;
  InputPort<msgs::Observation> mates_;
  InputPort<msgs::TeamStates> team_;
  OutputPort<msgs::TargetEstimate> target_;
  OutputPort<msgs::MergedCovariance> merged_;
  StateHandle<EstimatorState> state_;
  int id_ = 1;
  double max_age_ = 0.3;
};

}  // namespace cohort
