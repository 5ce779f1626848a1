#include "components/metrics/formation_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cohort::metrics {
namespace {

constexpr double kPi = 3.14159265358979323846;

double wrap(double a) {
  a = std::remainder(a, 2 * kPi);
  return a <= -kPi ? a + 2 * kPi : a;
}

}  // namespace

double distance(const Pose& r, const Point& t) {
  return std::hypot(t.x - r.x, t.y - r.y);
}

double facing_error(const Pose& r, const Point& t) {
  return wrap(std::atan2(t.y - r.y, t.x - r.x) - r.theta);
}

double inner_product(const Pose& r, const Point& t, const Point& v, double min_speed) {
  const double speed = std::hypot(v.x, v.y);
  const double d = distance(r, t);
  if (speed < min_speed || d <= 0) return 0;
  return ((t.x - r.x) * v.x + (t.y - r.y) * v.y) / (d * speed);
}

Cov observation_covariance(const Pose& r, const Point& t, double k1, double k2, double d_min) {
  const double d = std::max(distance(r, t), d_min);
  const double b = std::atan2(t.y - r.y, t.x - r.x);
  const double along = k1 * d * d, across = k2 * d;
  const double c = std::cos(b), s = std::sin(b);
  return {c * c * along + s * s * across, c * s * (along - across), s * s * along + c * c * across};
}

Cov merged_covariance(const std::vector<Pose>& robots, const Point& t, double k1, double k2) {
  double ixx = 0, ixy = 0, iyy = 0;  // information: sum of inverses
  for (const auto& r : robots) {
    const Cov c = observation_covariance(r, t, k1, k2);
    const double det = c.det();
    if (!(det > 0)) continue;
    ixx += c.yy / det, ixy -= c.xy / det, iyy += c.xx / det;
  }
  const double idet = ixx * iyy - ixy * ixy;
  if (!(idet > 0)) return {};
  return {iyy / idet, -ixy / idet, ixx / idet};
}

double min_pairwise_distance(const std::vector<Pose>& robots) {
  double m = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < robots.size(); ++i)
    for (std::size_t j = i + 1; j < robots.size(); ++j)
      m = std::min(m, std::hypot(robots[i].x - robots[j].x, robots[i].y - robots[j].y));
  return m;
}

std::vector<double> angular_gaps(const std::vector<Pose>& robots, const Point& t) {
  std::vector<double> a;
  for (const auto& r : robots) a.push_back(std::atan2(r.y - t.y, r.x - t.x));
  std::sort(a.begin(), a.end());
  std::vector<double> gaps;
  for (std::size_t i = 0; i < a.size(); ++i)
    gaps.push_back(i + 1 < a.size() ? a[i + 1] - a[i] : a.front() + 2 * kPi - a[i]);
  return gaps;
}

double smallest_gap(const std::vector<Pose>& robots, const Point& t) {
  const auto g = angular_gaps(robots, t);
  if (g.size() < 2) return 2 * kPi;
  return *std::min_element(g.begin(), g.end());
}

std::optional<Range> range(const Series& s, double from, double to) {
  std::optional<Range> r;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.t[i] < from || s.t[i] > to) continue;
    if (!r) r = Range{s.v[i], s.v[i]};
    r->min = std::min(r->min, s.v[i]);
    r->max = std::max(r->max, s.v[i]);
  }
  return r;
}

std::optional<double> value_at(const Series& s, double t) {
  const auto it = std::upper_bound(s.t.begin(), s.t.end(), t);
  if (it == s.t.begin()) return std::nullopt;
  return s.v[static_cast<std::size_t>(it - s.t.begin()) - 1];
}

std::optional<double> convergence_time(const Series& s, double goal, double tolerance) {
  return convergence_time(std::vector<Band>{{&s, goal, tolerance}});
}

std::optional<double> convergence_time(const std::vector<Band>& bands) {
  if (bands.empty() || !bands.front().series || bands.front().series->empty()) return std::nullopt;
  const std::size_t n = bands.front().series->size();
  for (const auto& b : bands)
    if (!b.series || b.series->size() != n) return std::nullopt;
  auto inside = [&](std::size_t i) {
    for (const auto& b : bands)
      if (!(std::abs(b.series->v[i] - b.goal) <= b.tolerance)) return false;
    return true;
  };
  std::size_t i = n;
  while (i > 0 && inside(i - 1)) --i;
  if (i == n) return std::nullopt;
  return bands.front().series->t[i];
}

TeamSeries evaluate(const std::vector<Frame>& frames, const Settings& s) {
  TeamSeries out;
  std::vector<Pose> poses;
  for (const auto& f : frames) {
    poses.clear();
    for (const auto& r : f.robots) poses.push_back(r.pose);
    out.min_pair_distance.add(f.t, min_pairwise_distance(poses));
    if (!f.target_present) continue;
    for (const auto& r : f.robots) {
      auto it = std::find_if(out.robots.begin(), out.robots.end(),
                             [&](const RobotSeries& x) { return x.id == r.id; });
      if (it == out.robots.end()) {
        out.robots.push_back({});
        it = out.robots.end() - 1;
        it->id = r.id;
      }
      it->distance.add(f.t, distance(r.pose, f.target));
      it->facing_error.add(f.t, facing_error(r.pose, f.target));
      it->inner_product.add(f.t, inner_product(r.pose, f.target, f.target_velocity, s.min_speed));
    }
    out.merged_det.add(f.t, merged_covariance(poses, f.target, s.k1, s.k2).det());
    out.smallest_gap.add(f.t, smallest_gap(poses, f.target));
  }
  return out;
}

Summary summarize(const TeamSeries& ts, const Settings& s) {
  Summary out;
  bool all_converged = !ts.robots.empty();
  double last = 0;
  for (const auto& r : ts.robots) {
    RobotSummary rs;
    rs.id = r.id;
    if (!r.distance.empty()) {
      rs.final_distance = r.distance.v.back();
      rs.final_facing_error = r.facing_error.v.back();
      rs.final_inner_product = r.inner_product.v.back();
    }
    rs.convergence_time = convergence_time(
        {{&r.distance, s.d_val, s.distance_tolerance}, {&r.facing_error, 0.0, s.facing_tolerance}});
    if (rs.convergence_time)
      last = std::max(last, *rs.convergence_time);
    else
      all_converged = false;
    out.robots.push_back(rs);
  }
  if (all_converged) out.team_convergence_time = last;
  if (!ts.merged_det.empty()) {
    out.initial_merged_det = ts.merged_det.v.front();
    out.final_merged_det = ts.merged_det.v.back();
  }
  out.min_pair_distance = std::numeric_limits<double>::infinity();
  for (double d : ts.min_pair_distance.v) out.min_pair_distance = std::min(out.min_pair_distance, d);
  if (!ts.smallest_gap.empty()) out.final_smallest_gap = ts.smallest_gap.v.back();
  return out;
}

CollisionCount count_collisions(const std::vector<Contact>& contacts) {
  CollisionCount c;
  for (const auto& k : contacts) {
    ++c.total;
    if (!c.first || k.t < *c.first) c.first = k.t;
    const int lo = std::min(k.a, k.b), hi = std::max(k.a, k.b);
    if (lo > 0)
      ++c.robot_robot;
    else if (lo == 0 && hi > 0)
      ++c.robot_ball;
    else if (lo < 0 && hi > 0)
      ++c.robot_obstacle;
    else if (lo < 0 && hi == 0)
      ++c.ball_obstacle;
  }
  return c;
}

double worst_gap_error(const std::vector<Pose>& robots, const Point& target) {
  const auto gaps = angular_gaps(robots, target);
  if (gaps.size() < 2) return 0;
  const double even = 2 * kPi / static_cast<double>(gaps.size());
  double worst = 0;
  for (double g : gaps) worst = std::max(worst, std::fabs(g - even));
  return worst;
}

double mean_speed(const std::vector<Frame>& frames, double from, double to) {
  double sum = 0;
  int n = 0;
  for (std::size_t k = 1; k < frames.size(); ++k) {
    if (frames[k].t < from || frames[k].t > to) continue;
    const double dt = frames[k].t - frames[k - 1].t;
    for (std::size_t r = 0; r < frames[k].robots.size() && r < frames[k - 1].robots.size(); ++r) {
      const Pose& a = frames[k - 1].robots[r].pose;
      const Pose& b = frames[k].robots[r].pose;
      sum += std::hypot(b.x - a.x, b.y - a.y) / dt, ++n;
    }
  }
  return n ? sum / n : 0;
}

std::size_t robot_wall_contacts(const std::vector<Contact>& contacts, std::size_t shapes) {
  const int last_shape = -static_cast<int>(shapes);  // walls are below it
  std::size_t n = 0;
  for (const auto& k : contacts) {
    const int lo = std::min(k.a, k.b), hi = std::max(k.a, k.b);
    if (hi > 0 && lo < last_shape) ++n;
  }
  return n;
}

}  // namespace cohort::metrics
