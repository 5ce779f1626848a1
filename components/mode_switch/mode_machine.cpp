#include "components/mode_switch/mode_machine.h"

#include <algorithm>

namespace cohort::modes {
namespace {

Liveness* find(ModeState& s, std::int32_t id) {
  auto it = std::lower_bound(s.members.begin(), s.members.end(), id,
                             [](const Liveness& l, std::int32_t v) { return l.id < v; });
  return (it != s.members.end() && it->id == id) ? &*it : nullptr;
}

void hear(ModeState& s, const MemberView& m, double now, double period) {
  const double heard = std::min(now, std::max(now - period, m.stamp));
  if (Liveness* l = find(s, m.id)) {
    if (m.stamp > l->last_stamp) {
      l->last_stamp = m.stamp;
      l->heard = heard;
      if (!l->alive && l->reviving_since < 0) l->reviving_since = heard;
    }
    return;
  }
  Liveness l;
  l.id = m.id;
  l.heard = heard;
  l.last_stamp = m.stamp;
  auto it = std::lower_bound(s.members.begin(), s.members.end(), m.id,
                             [](const Liveness& a, std::int32_t v) { return a.id < v; });
  s.members.insert(it, l);
}

void age(ModeState& s, const ModeConfig& c, double now) {
  for (Liveness& l : s.members) {
    const bool silent = now - l.heard >= c.t_leader;
    if (l.alive) {
      if (silent) {
        l.alive = false;
        l.reviving_since = -1;
      }
    } else if (l.reviving_since >= 0) {
      if (silent)
        l.reviving_since = -1;
      else if (now - l.reviving_since >= c.t_leader) {
        l.alive = true;
        l.reviving_since = -1;
      }
    }
  }
}

std::int32_t choose_leader(const ModeState& s, const ModeConfig& c, double now) {
  if (is_live(s, c, c.leader, now)) return c.leader;
  std::int32_t best = c.id;
  for (const Liveness& l : s.members)
    if (l.alive && l.id < best) best = l.id;
  return best;
}

}  // namespace

const char* to_string(Mode m) {
  return m == Mode::Track ? "track" : "follow";
}

bool is_live(const ModeState& s, const ModeConfig& c, std::int32_t id, double now) {
  if (id == c.id) return true;
  for (const Liveness& l : s.members)
    if (l.id == id) return l.alive;
  return now - s.start < c.t_leader;  // not heard of yet: give it time to appear
}

Transition update(ModeState& s, const ModeConfig& c, double now, double period, const TargetView* target,
                  const std::vector<MemberView>* team) {
  if (!s.started) {
    s.started = true;
    s.start = now;
    s.mode = c.initial;
    s.leader = c.leader;
    s.last_seen = now;
  }

  // Target: the newest sighting, and how long the target has been visible without a break. A
  // repeated old estimate (its producer stopped) is not "visible": its sighting ages past t_lost.
  bool visible = false;
  if (target) {
    const double seen_at = std::min(now, target->seen_at);
    visible = target->visible && now - seen_at < c.t_lost;
    if (target->visible) {
      s.last_seen = std::max(s.last_seen, seen_at);
      s.ever_seen = true;
    }
  }
  if (visible) {
    if (s.visible_since < 0) s.visible_since = std::min(now, target->seen_at);
  } else {
    s.visible_since = -1;
  }

  // Team liveness and the leader.
  if (team)
    for (const MemberView& m : *team) hear(s, m, now, period);
  age(s, c, now);
  const std::int32_t leader = choose_leader(s, c, now);

  Transition t;
  t.from = s.mode;
  t.to = s.mode;
  if (s.mode == Mode::Track && now - s.last_seen >= c.t_lost) {
    t.to = Mode::Follow;
    t.reason = s.ever_seen ? "target lost" : "no target";
  } else if (s.mode == Mode::Follow && visible && now - s.visible_since >= c.t_found) {
    t.to = Mode::Track;
    t.reason = "target found";
  }
  if (t.to == t.from && leader != s.leader) {
    if (!is_live(s, c, s.leader, now))
      t.reason = "leader silent";
    else if (leader == c.leader)
      t.reason = "leader back";
    else
      t.reason = "leader changed";
  }
  t.changed = t.to != t.from || leader != s.leader;
  t.leader = leader;
  s.mode = t.to;
  s.leader = leader;
  return t;
}

}  // namespace cohort::modes
