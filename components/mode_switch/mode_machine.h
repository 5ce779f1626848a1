// The target / leader mode state machine of one robot (framework-free, tested directly).
//
// Two modes: Track (a target is seen: cost 18) and Follow (no target: the leader searches, the
// others use cost 19 toward it). Each robot runs this machine on data the whole team shares:
// the fused target estimate (its own estimator fuses every robot's observations) and the team's
// states. Since the rule and the data are the same, the robots reach the same mode and leader,
// at most a step or two apart, without negotiating.
//
// Hysteresis, with two different conditions so that neither can undo the other at once:
//   Track -> Follow when no robot has seen the target for t_lost (measured from the last
//     sighting, i.e. estimate stamp - time_since_seen, not from when the estimate went invisible);
//   Follow -> Track when the fused estimate has been visible without a break for t_found.
//
// Leader: the preferred id (from the graph) while it is live; otherwise the lowest live id,
// this robot included. A robot is live while its state stamp keeps advancing: it dies when its
// newest stamp is t_leader old (a robot missing from the team message keeps its old stamp and
// so dies too) and lives again only after its stamp has advanced for t_leader without a silence,
// so a flickering robot does not flip the leadership back and forth. A robot never heard of is
// given t_leader from the start before it counts as dead.
//
// Clocks: a stamp is taken as the time it was heard, clamped to [now - period, now]. With one
// clock (simulation, processes on one host) silence is measured from the last measurement, so a
// dead leader is replaced within t_leader plus one period; with unsynchronised clocks the error
// stays under one period.
#pragma once

#include <cstdint>
#include <vector>

namespace cohort::modes {

enum class Mode : std::int32_t { Track = 0, Follow = 1 };

const char* to_string(Mode m);

struct ModeConfig {
  std::int32_t id = 1;         ///< this robot
  std::int32_t leader = 1;     ///< preferred leader in Follow
  double t_lost = 1.0;         ///< no sighting for this long leaves Track [s]
  double t_found = 0.5;        ///< visible this long returns to Track [s]
  double t_leader = 0.5;       ///< a robot silent this long is dead [s]
  Mode initial = Mode::Track;  ///< mode before anything is known
};

/// The fused target estimate as the machine reads it.
struct TargetView {
  bool visible = false;  ///< the estimator sees the target now
  double seen_at = 0;    ///< time of the latest sighting it fused [s] (stamp - time_since_seen)
};

/// One team member's latest state stamp.
struct MemberView {
  std::int32_t id = 0;
  double stamp = 0;  ///< [s]
};

/// What the machine knows of one team member.
struct Liveness {
  std::int32_t id = 0;
  double heard = 0;       ///< time of its newest stamp, clamped (see file comment) [s]
  double last_stamp = 0;  ///< newest stamp value [s]
  bool alive = true;
  double reviving_since = -1;  ///< when a dead robot's stamp started advancing again, or -1 [s]
};

struct ModeState {
  bool started = false;
  double start = 0;  ///< time of the first update [s]
  Mode mode = Mode::Track;
  std::int32_t leader = 0;
  double last_seen = 0;  ///< latest sighting of the target [s]
  bool ever_seen = false;
  double visible_since = -1;      ///< start of the current unbroken visibility, or -1 [s]
  std::vector<Liveness> members;  ///< sorted by id
};

/// A change of mode or leader.
struct Transition {
  bool changed = false;
  Mode from = Mode::Track;
  Mode to = Mode::Track;
  std::int32_t leader = 0;
  const char* reason = "";  ///< a string literal: "target lost", "target found", "leader silent", ...
};

/// One update at time `now` [s], one period `period` [s] after the last; `target` is null when no
/// estimate has ever arrived; `team` holds the members present in the latest team message (null:
/// no team message yet).
Transition update(ModeState& s, const ModeConfig& c, double now, double period, const TargetView* target,
                  const std::vector<MemberView>* team);

/// Whether robot `id` counts as live now (this robot always does).
bool is_live(const ModeState& s, const ModeConfig& c, std::int32_t id, double now);

}  // namespace cohort::modes
