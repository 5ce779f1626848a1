#include "components/estimator/estimator.h"

#include <cmath>

namespace cohort {

namespace {
estimation::TrackerSettings settings_from(Builder& b) {
  estimation::TrackerSettings s;
  s.mode = b.choice<estimation::Mode>("mode")
               .option("best_ball", estimation::Mode::BestBall)
               .option("fused", estimation::Mode::Fused)
               .doc(
                   "best_ball: update with the most certain observation (the paper's real robots); fused: "
                   "with all of them")
               .def(estimation::Mode::Fused);
  s.gate =
      b.real("gate")
          .range(1.0, 1e6)
          .doc("an observation whose squared Mahalanobis distance to the prediction exceeds this is ignored")
          .def(16.0);
  s.accel_noise = b.real("accel_noise")
                      .unit("m^2/s^3")
                      .range(0.0, 1e4)
                      .doc("target acceleration noise density q")
                      .def(1.0);
  s.velocity_decay = b.real("velocity_decay")
                         .unit("1/s")
                         .range(0.0, 100.0)
                         .doc("assumed decay rate of the target's velocity (-ln(B_FC)/T for a rolling ball)")
                         .def(0.0);
  s.initial_speed_sigma = b.real("initial_speed_sigma")
                              .unit("m/s")
                              .range(0.01, 100.0)
                              .doc("velocity uncertainty at the start")
                              .def(1.0);
  s.min_variance = b.real("min_variance")
                       .unit("m^2")
                       .range(0.0, 1.0)
                       .doc("added to every observation's variances")
                       .def(1e-6);
  s.lost_timeout = b.real("lost_timeout")
                       .unit("s")
                       .range(0.0, 1e6)
                       .doc("not visible after this long without an accepted observation")
                       .def(1.0);
  s.reinit_after = b.real("reinit_after")
                       .unit("s")
                       .range(0.0, 1e6)
                       .doc("restart after this long of rejected observations only")
                       .def(0.5);
  return s;
}
}  // namespace

Estimator::Estimator(Builder& b)
    : own_(b.input<msgs::Observation>("own", "this robot's camera")),
      mates_(b.input<msgs::Observation>("mates", "the teammates' cameras", Need::Many)),
      team_(b.input<msgs::TeamStates>("team", "the team; observations of robots not in it are ignored",
                                      Need::Optional)),
      target_(b.output<msgs::TargetEstimate>("target", "fused target position, velocity and covariance")),
      merged_(
          b.output<msgs::MergedCovariance>("merged", "Sigma_Merged of this step's accepted observations")) {
  b.doc(
      "Cooperative target estimator of one robot: constant-velocity Kalman filter over its own and its "
      "mates' "
      "observations, modes best_ball and fused, Mahalanobis gating, visible/lost and time since seen.");
  b.rate(25);
  b.feedthrough(true);
  id_ = static_cast<int>(b.integer("id").range(1, 1000).doc("robot this estimator is on").required());
  const estimation::TrackerSettings s = settings_from(b);
  max_age_ =
      b.real("max_age").unit("s").range(0.0, 1e6).doc("observations older than this are not used").def(0.3);
  // The tracker's settings live in the initial state: every context starts from them.
  state_ = b.state<EstimatorState>("tracker", EstimatorState{estimation::TargetTracker(s), {}, {}},
                                   "the constant-velocity filter and the last observation used per source");
}

bool Estimator::take(Context& ctx, const Sample<msgs::Observation>& s, std::uint64_t& seen,
                     const msgs::TeamStates* team, bool mate,
                     std::vector<estimation::Measurement>& out) const {
  if (!s || s.seq == seen) return false;
  seen = s.seq;
  const msgs::Observation& o = *s.value;
  if (!o.visible) return false;
  if (static_cast<double>(ctx.time_ns() - s.stamp_ns) * 1e-9 > max_age_) return false;
  if (mate && o.robot_id == id_) {
    ctx.warn("estimator: a mates connection carries this robot's own observation; ignored");
    return false;
  }
  if (mate && team && !team->find(o.robot_id)) return false;  // that robot left the team
  const msgs::Cov2& c = o.covariance;
  const bool finite = std::isfinite(o.position.x) && std::isfinite(o.position.y) && std::isfinite(c.xx) &&
                      std::isfinite(c.xy) && std::isfinite(c.yy);
  if (!finite || c.xx < 0 || c.yy < 0 || c.xx * c.yy - c.xy * c.xy < 0) {
    ctx.warn("estimator: observation with a non-finite or invalid covariance ignored");
    return false;
  }
  estimation::Measurement m;
  m.robot = o.robot_id;
  m.z << o.position.x, o.position.y;
  m.r << c.xx, c.xy, c.xy, c.yy;
  out.push_back(m);
  return true;
}

void Estimator::step(Context& ctx) const {
  EstimatorState& st = ctx.state(state_);
  const std::size_t mates = ctx.count(mates_);
  if (st.seen_seq.size() != mates + 1) st.seen_seq.assign(mates + 1, 0);
  const msgs::TeamStates* team = ctx.get(team_);
  st.fresh.clear();
  take(ctx, ctx.sample(own_), st.seen_seq[0], team, false, st.fresh);
  for (std::size_t k = 0; k < mates; ++k)
    take(ctx, ctx.sample(mates_, k), st.seen_seq[k + 1], team, true, st.fresh);

  const double t = ctx.time();
  const estimation::TrackerOutput& e = st.tracker.step(t, st.fresh);
  msgs::TargetEstimate& out = ctx.write(target_);
  out.robot_id = id_;
  out.visible = e.visible;
  out.position = {e.position.x(), e.position.y()};
  out.velocity = {e.velocity.x(), e.velocity.y()};
  out.covariance = {e.covariance(0, 0), e.covariance(0, 1), e.covariance(1, 1)};
  out.time_since_seen =
      std::isfinite(e.time_since_seen) ? e.time_since_seen : t;  // never seen: since the start
  out.observers = e.fused;
  out.stamp = t;
  msgs::MergedCovariance& m = ctx.write(merged_);
  m.robot_id = id_;
  m.observers = e.accepted;
  m.covariance = {e.merged(0, 0), e.merged(0, 1), e.merged(1, 1)};
  m.det = e.merged.determinant();
  m.stamp = t;
}

}  // namespace cohort
