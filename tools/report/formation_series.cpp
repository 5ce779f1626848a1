#include "tools/report/formation_series.h"

#include <cmath>
#include <map>
#include <optional>

namespace cohort::report {

namespace {

// Walks a time-sorted vector alongside increasing query times: the latest element at or
// before t, or nullptr.
template <class T>
class Latest {
 public:
  explicit Latest(const std::vector<Timed<T>>* v) : v_(v) {}
  const T* at(double t) {
    if (!v_) return nullptr;
    while (next_ < v_->size() && (*v_)[next_].t <= t) ++next_;
    return next_ == 0 ? nullptr : &(*v_)[next_ - 1].msg;
  }

 private:
  const std::vector<Timed<T>>* v_;
  std::size_t next_ = 0;
};

struct Reference {
  metrics::Point position, velocity;
};

}  // namespace

FormationSeries formation_series(const RunData& run, double min_speed) {
  FormationSeries s;
  for (const auto& [id, ms] : run.merged) {
    for (const auto& m : ms)
      if (m.msg.observers > 0) s.merged_det.add(m.t, m.msg.det);
    if (!s.merged_det.empty()) {
      s.merged_robot = id;
      break;  // the lowest robot id that merged anything: every fused estimator sees the same
    }
  }
  for (const auto& b : run.ball)
    if (b.msg.present) s.ball_path.push_back({b.t, b.msg.position});

  Latest<msgs::BallTruth> ball(run.ball_topic.empty() ? nullptr : &run.ball);
  std::map<int, Latest<msgs::Mode>> modes;
  std::map<int, Latest<msgs::TargetEstimate>> estimates;
  std::map<int, RobotTrack> tracks;
  for (const auto& frame : run.states) {
    const double t = frame.t;
    s.has_frames = true;
    s.last_frame_t = t;
    const msgs::BallTruth* b = ball.at(t);
    std::vector<metrics::Pose> poses;
    for (const auto& r : frame.msg.robots) {
      const metrics::Pose pose{r.pose.x, r.pose.y, r.pose.theta};
      poses.push_back(pose);
      RobotTrack& tr = tracks[r.id];
      tr.id = r.id;
      tr.t.push_back(t);
      tr.pose.push_back(pose);
      tr.speed.push_back(std::hypot(r.velocity.vx, r.velocity.vy));

      auto mi = modes.find(r.id);
      if (mi == modes.end()) {
        const auto v = run.modes.find(r.id);
        mi = modes.emplace(r.id, Latest<msgs::Mode>(v == run.modes.end() ? nullptr : &v->second)).first;
      }
      const msgs::Mode* mode = mi->second.at(t);
      tr.final_mode = mode ? mode->formation : msgs::FormationMode::Track;
      tr.final_leader = mode ? mode->leader_id : 0;

      std::optional<Reference> ref;
      if (tr.final_mode == msgs::FormationMode::Follow) {
        if (tr.final_leader != r.id)
          if (const auto* l = frame.msg.find(tr.final_leader))
            ref = Reference{{l->pose.x, l->pose.y}, {l->velocity.vx, l->velocity.vy}};
      } else if (!run.ball_topic.empty()) {
        if (b && b->present) ref = Reference{{b->position.x, b->position.y}, {b->velocity.x, b->velocity.y}};
      } else {
        auto ei = estimates.find(r.id);
        if (ei == estimates.end()) {
          const auto v = run.estimates.find(r.id);
          ei = estimates
                   .emplace(r.id,
                            Latest<msgs::TargetEstimate>(v == run.estimates.end() ? nullptr : &v->second))
                   .first;
        }
        if (const auto* e = ei->second.at(t); e && e->visible)
          ref = Reference{{e->position.x, e->position.y}, {e->velocity.x, e->velocity.y}};
      }
      if (ref) {
        tr.distance.add(t, metrics::distance(pose, ref->position));
        tr.facing_error.add(t, metrics::facing_error(pose, ref->position));
        tr.inner_product.add(t, metrics::inner_product(pose, ref->position, ref->velocity, min_speed));
      }
    }
    if (poses.size() >= 2) s.min_pair_distance.add(t, metrics::min_pairwise_distance(poses));
  }
  for (auto& [id, tr] : tracks) s.robots.push_back(std::move(tr));
  return s;
}

}  // namespace cohort::report
