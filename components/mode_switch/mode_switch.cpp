#include "components/mode_switch/mode_switch.h"

#include <vector>

namespace cohort {
namespace {

msgs::FormationMode to_msg(modes::Mode m) {
  return m == modes::Mode::Track ? msgs::FormationMode::Track : msgs::FormationMode::Follow;
}

}  // namespace

ModeSwitch::ModeSwitch(Builder& b)
    : target_(b.input<msgs::TargetEstimate>("target", "this robot's fused target estimate", Need::Optional)),
      team_(b.input<msgs::TeamStates>("team", "states of the team's robots")),
      mates_(b.input<msgs::Observation>(
          "mates",
          "the mates' camera observations, one every frame: a mate whose camera falls "
          "silent is as silent as one whose state does (its process is gone)",
          Need::Many)),
      mode_(b.output<msgs::Mode>("mode", "mode and leader this robot acts in, every step")),
      switches_(b.output<msgs::ModeSwitch>("switches", "one event per change of mode or leader")),
      state_(b.state<modes::ModeState>("machine", {}, "mode, sightings and team liveness")),
      beats_(b.state<std::vector<MateBeat>>("beats", {}, "the mates' newest camera frames")) {
  b.doc(
      "Target / leader mode switch: leaves Track when no robot has seen the target for t_lost, returns "
      "after t_found of visibility; the leader is `leader` while live, else the lowest live id.");
  b.rate(100);
  b.feedthrough(true);
  config_.id = static_cast<std::int32_t>(b.integer("id").range(1, 1000).doc("this robot's id").required());
  config_.leader = static_cast<std::int32_t>(
      b.integer("leader").range(1, 1000).doc("preferred leader's id when the target is absent").required());
  config_.t_lost =
      b.real("t_lost").unit("s").range(0.0, 60.0).doc("no sighting for this long leaves Track").def(1.0);
  config_.t_found =
      b.real("t_found").unit("s").range(0.0, 60.0).doc("visible this long returns to Track").def(0.5);
  config_.t_leader = b.real("t_leader")
                         .unit("s")
                         .range(0.001, 60.0)
                         .doc("a robot whose state is silent this long is dead")
                         .def(0.5);
  config_.initial = b.choice<modes::Mode>("initial")
                        .option("track", modes::Mode::Track)
                        .option("follow", modes::Mode::Follow)
                        .doc("mode before anything is known")
                        .def(modes::Mode::Track);
}

void ModeSwitch::step(Context& ctx) const {
  modes::ModeState& s = ctx.state(state_);
  const double now = ctx.time();

  modes::TargetView view;
  const msgs::TargetEstimate* est = ctx.get(target_);
  if (est) {
    view.visible = est->visible;
    view.seen_at = est->stamp - est->time_since_seen;
  }
  const msgs::TeamStates* team = ctx.get(team_);
  const std::vector<modes::MemberView> members =
      team ? this->members(ctx, *team) : std::vector<modes::MemberView>{};

  const modes::Transition t =
      modes::update(s, config_, now, ctx.period(), est ? &view : nullptr, team ? &members : nullptr);

  msgs::Mode& m = ctx.write(mode_);
  m.robot_id = config_.id;
  m.formation = to_msg(s.mode);
  m.leader_id = s.leader;
  m.stamp = now;
  if (t.changed) {
    msgs::ModeSwitch& e = ctx.write(switches_);
    e.robot_id = config_.id;
    e.time = now;
    e.from = to_msg(t.from);
    e.to = to_msg(t.to);
    e.leader_id = t.leader;
    e.reason.assign(t.reason);
  }
}

// A member's state stamp, or the time its camera's next frame was due if that is earlier: a
// simulated plant publishes every robot's state, so when a mate's process dies only the mate's
// own outputs stop. A camera that keeps its rate is never late, so it changes nothing.
std::vector<modes::MemberView> ModeSwitch::members(Context& ctx, const msgs::TeamStates& team) const {
  std::vector<modes::MemberView> members;
  members.reserve(team.robots.size());
  for (const auto& r : team.robots) members.push_back({r.id, r.stamp});
  std::vector<MateBeat>& beats = ctx.state(beats_);
  beats.resize(ctx.count(mates_));
  for (std::size_t k = 0; k < beats.size(); ++k) {
    const Sample<msgs::Observation> frame = ctx.sample(mates_, k);
    if (!frame) continue;
    MateBeat& b = beats[k];
    const double stamp = static_cast<double>(frame.stamp_ns) * 1e-9;
    if (frame.seq != b.seq) {
      b.period = b.seq ? stamp - b.last : 0;
      b.seq = frame.seq;
      b.last = stamp;
    }
    const double due = b.last + b.period;
    for (auto& m : members)
      if (m.id == frame.value->robot_id && due < m.stamp) m.stamp = due;
  }
  return members;
}

}  // namespace cohort
