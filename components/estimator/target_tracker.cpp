#include "components/estimator/target_tracker.h"

#include <algorithm>

namespace cohort::estimation {
namespace {

// The more certain of two observations: the smaller covariance determinant.
bool more_certain(const Measurement& a, const Measurement& b) {
  return a.r.determinant() < b.r.determinant();
}

// The observation most others agree with (within the gate), the most certain among equals: a
// single wild observation cannot seed the filter while two good ones disagree with it.
std::size_t most_supported(const std::vector<Measurement>& fresh, double gate) {
  std::vector<int> support(fresh.size(), 0);
  for (std::size_t i = 0; i < fresh.size(); ++i)
    for (std::size_t j = 0; j < fresh.size(); ++j) {
      const Vec2 d = fresh[i].z - fresh[j].z;
      if (i != j && d.dot((fresh[i].r + fresh[j].r).ldlt().solve(d)) <= gate) ++support[i];
    }
  std::size_t seed = 0;
  for (std::size_t i = 1; i < fresh.size(); ++i)
    if (support[i] > support[seed] || (support[i] == support[seed] && more_certain(fresh[i], fresh[seed])))
      seed = i;
  return seed;
}

}  // namespace

Mat2 merge_covariances(const std::vector<Mat2>& covs) {
  if (covs.empty()) return Mat2::Zero();
  Mat2 info = Mat2::Zero();
  for (const auto& c : covs) info += c.inverse();
  return info.inverse();
}

void TargetTracker::restart(const Measurement& m) {
  f_.reset(m.z, m.r, s_.initial_speed_sigma);
  out_.restarted = true;
}

const TrackerOutput& TargetTracker::step(double t, const std::vector<Measurement>& fresh_in) {
  out_.fused = 0;
  out_.accepted = 0;
  out_.rejected = 0;
  out_.restarted = false;
  out_.merged.setZero();
  std::vector<Measurement> fresh = fresh_in;
  for (auto& m : fresh) m.r += Mat2::Identity() * s_.min_variance;

  if (out_.initialized) f_.predict(t - t_, s_.accel_noise, s_.velocity_decay);
  t_ = t;

  // Observations are kept by index into `fresh`; `seed` is the one a (re)start began from,
  // already in the filter.
  std::size_t seed = fresh.size();
  if (!out_.initialized && !fresh.empty()) {
    seed = most_supported(fresh, s_.gate);
    restart(fresh[seed]);
    out_.initialized = true;
  }
  const std::vector<std::size_t> accepted = gate(fresh, seed);
  if (!accepted.empty())
    fuse(t, fresh, accepted, seed);
  else if (!rejected_.empty())
    recover(t);
  out_.rejected = static_cast<int>(rejected_.size());
  out_.time_since_seen = last_accept_ < 0 ? std::numeric_limits<double>::infinity() : t - last_accept_;
  out_.visible = last_accept_ >= 0 && out_.time_since_seen <= s_.lost_timeout;
  out_.position = f_.position();
  out_.velocity = f_.velocity();
  out_.covariance = f_.position_covariance();
  return out_;
}

std::vector<std::size_t> TargetTracker::gate(const std::vector<Measurement>& fresh, std::size_t seed) {
  // Every observation against the same prediction, so that the order does not matter.
  std::vector<std::size_t> accepted;
  rejected_.clear();
  for (std::size_t i = 0; i < fresh.size(); ++i) {
    if (i == seed || f_.mahalanobis2(fresh[i].z, fresh[i].r) <= s_.gate)
      accepted.push_back(i);
    else
      rejected_.push_back(fresh[i]);
  }
  return accepted;
}

void TargetTracker::fuse(double t, const std::vector<Measurement>& fresh,
                         const std::vector<std::size_t>& accepted, std::size_t seed) {
  if (s_.mode == Mode::BestBall) {
    const std::size_t best =
        *std::min_element(accepted.begin(), accepted.end(),
                          [&](std::size_t a, std::size_t b) { return more_certain(fresh[a], fresh[b]); });
    if (best != seed) f_.update(fresh[best].z, fresh[best].r);
    out_.fused = 1;
  } else {
    for (std::size_t i : accepted)
      if (i != seed) f_.update(fresh[i].z, fresh[i].r);
    out_.fused = static_cast<int>(accepted.size());
  }
  out_.accepted = static_cast<int>(accepted.size());
  std::vector<Mat2> covs;
  for (std::size_t i : accepted) covs.push_back(fresh[i].r);
  out_.merged = merge_covariances(covs);
  last_accept_ = t;
  first_reject_ = -1;
}

void TargetTracker::recover(double t) {
  if (first_reject_ < 0) first_reject_ = t;
  if (t - first_reject_ < s_.reinit_after) return;
  auto best = std::min_element(rejected_.begin(), rejected_.end(), more_certain);
  restart(*best);
  out_.fused = 1;
  out_.accepted = 1;
  out_.merged = best->r;
  last_accept_ = t;
  first_reject_ = -1;
  rejected_.erase(best);
}

}  // namespace cohort::estimation
