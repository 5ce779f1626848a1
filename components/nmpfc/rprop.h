// Resilient propagation (Riedmiller and Braun 1993, the paper's ref. [25]) in the iRprop- form
// of Igel and Huesken, with one addition: global backtracking. A step that raises the cost is
// taken back, and the steps of the coordinates whose gradient changed sign across it (those that
// overshot, as in iRprop+) are shrunk; so every iteration ends at a cost no higher than where it
// began (the iterate is always the best point seen).
//
// Per coordinate k, with gradient g and step size D:
//   sign(g_k) == sign of the last accepted g_k  ->  D_k = min(D_k eta+, D_max_k)
//   sign changed                               ->  D_k = max(D_k eta-, D_min), skip k this time
//   x_k -= sign(g_k) D_k, then x = project(x)
// Only signs of the gradient are used, so a kink of a 1-norm term does not upset the step size.
//
// It stops when every step is below tol, or when a rejected try changes no step and was made from
// forgotten signs: the next try would be the same point, rejected again, to the iteration limit
// (a coordinate pressed against a limit whose gradient never changes sign keeps its large step,
// while the one that flipped is already at D_min). Stopping there returns the same point as
// running on.
#pragma once

#include <algorithm>
#include <cmath>

#include "components/nmpfc/settings.h"

namespace cohort::nmpfc {

namespace rprop_detail {
/// After a rejected try: shrinks the steps of the coordinates that moved and whose gradient
/// changed sign across it (every one that moved when none did, or when shrink_all), and forgets
/// the signs. Returns whether any step changed.
template <class Vec>
bool shrink_on_reject(const Vec& g, const Vec& g_trial, const Vec& dir, int n, const RpropParams& p,
                      Vec& step, Vec& g_last) {
  bool flipped = false;
  for (int k = 0; k < n && !p.shrink_all_on_reject; ++k)
    flipped = flipped || (dir[k] != 0 && g_trial[k] * g[k] < 0);
  bool changed = false;
  for (int k = 0; k < n; ++k) {
    if (dir[k] != 0 && (!flipped || g_trial[k] * g[k] < 0)) {
      const double before = step[k];
      step[k] = std::max(step[k] * p.eta_minus, p.step_min);
      changed = changed || step[k] != before;
    }
    g_last[k] = 0;
  }
  return changed;
}
}  // namespace rprop_detail

/// What a minimisation did.
struct RpropStats {
  int iterations = 0;   ///< iterations run
  int accepted = 0;     ///< of which lowered (or kept) the cost
  int evaluations = 0;  ///< calls of the objective
  double start = 0;     ///< cost at the (projected) start
  double final = 0;     ///< cost at the returned point
};

/// Minimises f over the first n entries of x (a fixed-size Eigen vector).
///   f(x, g) -> cost, fills the gradient g;  project(x) makes x feasible in place.
///   step0, step_max: per-coordinate first and largest step.
///   tie: the direction (+1 up, -1 down, 0 stay) to move a coordinate whose gradient is exactly
///        zero; a deterministic way off a symmetric saddle (controller.cpp). A bad try is rejected
///        like any other step.
///   trace (optional, at least p.iterations + 1 entries): cost after each iteration, trace[0] the start.
template <class Vec, class F, class Project>
RpropStats rprop_minimize(F&& f, Project&& project, Vec& x, int n, const Vec& step0, const Vec& step_max,
                          const Vec& tie, const RpropParams& p, double* trace = nullptr) {
  RpropStats st;
  project(x);
  Vec g, g_last, trial, g_trial, dir, step = step0;
  g_last.setZero();
  dir.setZero();
  double fx = f(x, g);
  st.evaluations = 1;
  st.start = fx;
  if (trace) trace[0] = fx;
  for (int it = 0; it < p.iterations; ++it) {
    ++st.iterations;
    bool moved = false, stationary = true, forgotten = true;
    double largest = 0;
    for (int k = 0; k < n; ++k) forgotten = forgotten && g_last[k] == 0;
    trial = x;
    for (int k = 0; k < n; ++k) {
      const double s = g[k] * g_last[k];
      if (s > 0) {
        step[k] = std::min(step[k] * p.eta_plus, step_max[k]);
      } else if (s < 0) {
        step[k] = std::max(step[k] * p.eta_minus, p.step_min);
      }
      dir[k] =
          s < 0 ? 0.0 : (g[k] > 0 ? 1.0 : (g[k] < 0 ? -1.0 : -tie[k]));  // iRprop-: no move on a sign change
      trial[k] -= dir[k] * step[k];
      moved = moved || dir[k] != 0;
      stationary = stationary && g[k] == 0 && tie[k] == 0;
      largest = std::max(largest, step[k]);
    }
    if (stationary || largest < p.tol) {
      if (trace) trace[it + 1] = fx;
      break;
    }
    if (moved) {
      project(trial);
      const double ft = f(trial, g_trial);
      ++st.evaluations;
      if (ft <= fx) {
        ++st.accepted;
        x = trial;
        fx = ft;
        for (int k = 0; k < n; ++k) g_last[k] = dir[k] != 0 ? g[k] : 0.0;
        g = g_trial;
      } else {
        // Backtrack: stay where we are. The coordinates whose gradient changed sign at the trial
        // stepped over a minimum or a kink: shrink them. Forget the signs, so the next try grows
        // nothing; if it would be this one again, stop.
        const bool changed = rprop_detail::shrink_on_reject(g, g_trial, dir, n, p, step, g_last);
        if (!changed && forgotten) {
          if (trace) trace[it + 1] = fx;
          break;
        }
      }
    } else {
      for (int k = 0; k < n; ++k) g_last[k] = 0;  // every coordinate changed sign: restart the signs
    }
    if (trace) trace[it + 1] = fx;
  }
  st.final = fx;
  return st;
}

}  // namespace cohort::nmpfc
