#include "tools/report/formation_report.h"

#include <algorithm>
#include <cmath>

namespace cohort::report {

namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

// The series' value at time t exactly, else nothing (the reference was absent then).
std::optional<double> value_at_exactly(const metrics::Series& s, double t) {
  if (s.empty() || s.t.back() != t) return std::nullopt;
  return s.v.back();
}

}  // namespace

const char* mode_name(msgs::FormationMode m) {
  return m == msgs::FormationMode::Follow ? "follow" : "track";
}

FormationReport formation_report(const RunData& run, const FormationSeries& series,
                                 const MetricsSettings& s) {
  FormationReport r;
  r.duration = std::max(0.0, run.end_s - run.start_s);
  r.d_val = s.d_val;
  r.tolerance = s.tolerance;
  r.states_topic = run.states_topic;
  r.ball_topic = run.ball_topic;
  if (!run.collisions_topic.empty()) r.collisions = run.collisions.total;
  if (!series.min_pair_distance.empty())
    r.min_pair_distance =
        *std::min_element(series.min_pair_distance.v.begin(), series.min_pair_distance.v.end());
  if (!series.merged_det.empty()) {
    r.det_first = series.merged_det.v.front();
    r.det_last = series.merged_det.v.back();
    r.det_robot = series.merged_robot;
  }
  r.switches = run.switches;

  std::vector<metrics::Pose> final_poses;
  for (const RobotTrack& tr : series.robots) {
    RobotReport rr;
    rr.id = tr.id;
    rr.mode = mode_name(tr.final_mode);
    if (tr.final_mode == msgs::FormationMode::Follow) {
      rr.leader = tr.final_leader;
      rr.role = tr.final_leader == tr.id ? "leader" : "follower";
    } else {
      rr.role = "tracker";
    }
    const double last = tr.t.back();
    rr.final_distance = value_at_exactly(tr.distance, last);
    if (const auto f = value_at_exactly(tr.facing_error, last)) rr.final_facing_error_deg = *f * kDeg;
    rr.final_inner_product = value_at_exactly(tr.inner_product, last);
    rr.final_speed = tr.speed.back();
    if (rr.final_distance) rr.converged_at = metrics::convergence_time(tr.distance, s.d_val, s.tolerance);
    if (last == series.last_frame_t) final_poses.push_back(tr.pose.back());
    r.robots.push_back(rr);
  }

  // Gaps around the ball where it is at the end (around nothing when it is gone).
  if (!run.ball.empty() && run.ball.back().msg.present && !final_poses.empty()) {
    const auto& p = run.ball.back().msg.position;
    for (double g : metrics::angular_gaps(final_poses, {p.x, p.y}))
      r.final_angular_gaps_deg.push_back(g * kDeg);
  }
  return r;
}

}  // namespace cohort::report
