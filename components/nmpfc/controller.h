// One robot's NMPFC solve: predict (scene.h), minimise the cost (cost.h) with RPROP (rprop.h)
// under the command limits (limits.h), from a warm start.
#pragma once

#include "components/nmpfc/cost.h"
#include "components/nmpfc/rprop.h"
#include "components/nmpfc/scene.h"
#include "components/nmpfc/settings.h"

namespace cohort::nmpfc {

/// The result of one solve.
struct Solution {
  Controls u = Controls::Zero();  ///< the optimised moves U(k..k+Nc-1), body frame
  BodyCmd command;                ///< U(k): what to send now
  Terms terms;                    ///< cost terms at u
  Trajectory trajectory;          ///< predicted poses k..k+Np under u
  RpropStats stats;
};

/// The warm start: the previous solution shifted one step earlier, its last move repeated.
Controls shift(const Controls& u, int nc);

/// Every move equal to `m` (the cold start: keep doing what the robot does).
Controls hold(const BodyCmd& m, int nc);

/// Solves one robot's problem from `start` (projected onto the limits first). The inputs must be
/// finite and validate(c) must be "". trace: optional, c.rprop.iterations + 1 entries, the cost
/// after each iteration. Allocates nothing on the heap.
Solution solve(const Config& c, const Problem& p, const Controls& start, double* trace = nullptr);

/// As solve(), with the prediction already done (benchmarks and tests reuse a scene).
Solution solve_scene(const Config& c, const Scene& s, double dt, const Controls& start,
                     double* trace = nullptr);

}  // namespace cohort::nmpfc
