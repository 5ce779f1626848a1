#include "tests/target_loss/target_loss_run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "components/msgs/world.h"
#include "framework/exec/executor.h"
#include "framework/graph/loader.h"
#include "tests/support/graph_run.h"

namespace cohort::target_loss_test {
namespace {

bool starts_with(const std::string& s, const std::string& p) {
  return s.compare(0, p.size(), p) == 0;
}
bool ends_with(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

}  // namespace

const msgs::RobotState* Sample::find(std::int32_t id) const {
  for (const auto& r : robots)
    if (r.id == id) return &r;
  return nullptr;
}

ScenarioRun run_graph(const RunSpec& spec) {
  ScenarioRun run;
  auto g = testing::load_test_graph(spec.graph, spec.overrides, spec.seed);
  if (!g) return run;
  Executor ex(*g, testing::all_components());
  const int states = ex.find_topic("plant.states");
  const int ball = ex.find_topic("plant.ball");
  const int collisions = ex.find_topic("plant.collisions");
  const int heard = ex.find_topic(spec.heard_topic);
  if (states < 0 || ball < 0 || collisions < 0 || heard < 0) {
    ADD_FAILURE() << spec.graph << " lacks plant.states, plant.ball, plant.collisions or "
                  << spec.heard_topic;
    return run;
  }
  const auto sample_ns = static_cast<std::int64_t>(spec.sample_period * 1e9 + 0.5);
  const Slot* ball_slot = ex.topics()[ball].slot;
  ex.subscribe(states, [&](const Topic&, const Slot& s) {
    if (s.stamp_ns % sample_ns != 0) return;
    const auto& team = *static_cast<const msgs::TeamStates*>(s.data);
    Sample smp;
    smp.t = static_cast<double>(s.stamp_ns) * 1e-9;
    smp.robots.assign(team.robots.begin(), team.robots.end());
    smp.ball = *static_cast<const msgs::BallTruth*>(ball_slot->data);  // the plant wrote both this step
    run.samples.push_back(smp);
  });
  ex.subscribe(heard, [&](const Topic&, const Slot& s) {
    for (const auto& r : static_cast<const msgs::TeamStates*>(s.data)->robots) {
      double& last = run.last_relayed[r.id];
      last = std::max(last, r.stamp);
    }
  });
  testing::ContactLog contacts;
  ex.subscribe(collisions, [&](const Topic&, const Slot& s) {
    contacts.add(*static_cast<const msgs::CollisionLog*>(s.data));
  });
  for (std::size_t i = 0; i < ex.topics().size(); ++i) {
    const Topic& topic = ex.topics()[i];
    const int ti = static_cast<int>(i);
    if (starts_with(topic.name, "vision_") && ends_with(topic.name, ".observation")) {
      ex.subscribe(ti, [&](const Topic&, const Slot& s) {
        const auto& o = *static_cast<const msgs::Observation*>(s.data);
        if (o.visible) run.sightings.push_back(static_cast<double>(s.stamp_ns) * 1e-9);
      });
    } else if (starts_with(topic.name, "mode_") && ends_with(topic.name, ".switches")) {
      ex.subscribe(ti, [&](const Topic&, const Slot& s) {
        const auto& e = *static_cast<const msgs::ModeSwitch*>(s.data);
        run.switches.push_back({e.time, e.robot_id, e.from, e.to, e.leader_id, e.reason.str()});
      });
    } else if (starts_with(topic.name, "planner_") && ends_with(topic.name, ".path")) {
      ex.subscribe(ti, [&](const Topic& t, const Slot& s) {
        std::string json = t.name + " ";
        t.type->to_json(s.data, json);
        run.paths.push_back(json);
      });
    }
  }
  for (std::size_t i = 0; i < ex.size(); ++i)
    if (ex.schema(i).type == "mode_switch") run.mode_period = static_cast<double>(ex.period_ns(i)) * 1e-9;
  const RunResult r = ex.run({});
  run.contacts = contacts.contacts();
  run.collisions_total = contacts.total();
  run.sim_s = r.sim_s;
  run.wall_s = r.wall_s;
  std::sort(run.sightings.begin(), run.sightings.end());
  return run;
}

std::optional<double> last_sighting(const ScenarioRun& run, double t) {
  auto it = std::upper_bound(run.sightings.begin(), run.sightings.end(), t + 1e-12);
  if (it == run.sightings.begin()) return std::nullopt;
  return *(it - 1);
}

std::vector<Switch> switches_of(const ScenarioRun& run, std::int32_t robot) {
  std::vector<Switch> out;
  for (const auto& s : run.switches)
    if (s.robot == robot) out.push_back(s);
  return out;
}

std::pair<msgs::FormationMode, std::int32_t> mode_at(const ScenarioRun& run, std::int32_t robot, double t,
                                                     msgs::FormationMode initial,
                                                     std::int32_t initial_leader) {
  std::pair<msgs::FormationMode, std::int32_t> m{initial, initial_leader};
  for (const auto& s : run.switches)
    if (s.robot == robot && s.t <= t + 1e-12) m = {s.to, s.leader};
  return m;
}

std::vector<const Sample*> straight_stretches(const ScenarioRun& run, std::int32_t leader, double from,
                                              double to, double settle, double degrees, double min_speed) {
  const double tol = degrees * std::acos(-1.0) / 180;
  std::vector<const Sample*> out;
  for (std::size_t i = 0; i < run.samples.size(); ++i) {
    const Sample& s = run.samples[i];
    if (s.t < from || s.t > to) continue;
    const msgs::RobotState* l = s.find(leader);
    if (!l || std::hypot(l->velocity.vx, l->velocity.vy) < min_speed) continue;
    const double heading = std::atan2(l->velocity.vy, l->velocity.vx);
    bool straight = true;
    for (std::size_t j = i; j-- > 0 && run.samples[j].t >= s.t - settle;) {
      const msgs::RobotState* p = run.samples[j].find(leader);
      if (!p || std::hypot(p->velocity.vx, p->velocity.vy) < min_speed ||
          std::fabs(std::remainder(std::atan2(p->velocity.vy, p->velocity.vx) - heading,
                                   2 * std::acos(-1.0))) > tol) {
        straight = false;
        break;
      }
    }
    if (straight && s.t - settle >= from) out.push_back(&s);
  }
  return out;
}

double follow_inner_product(const msgs::RobotState& f, const msgs::RobotState& l) {
  const double dx = f.pose.x - l.pose.x, dy = f.pose.y - l.pose.y;
  const double n = std::hypot(dx, dy), v = std::hypot(l.velocity.vx, l.velocity.vy);
  if (n < 1e-9 || v < 1e-9) return 0;
  return (dx * l.velocity.vx + dy * l.velocity.vy) / (n * v);
}

double distance(const msgs::RobotState& a, const msgs::RobotState& b) {
  return std::hypot(a.pose.x - b.pose.x, a.pose.y - b.pose.y);
}

std::vector<metrics::Frame> frames(const ScenarioRun& run, double from, double to) {
  std::vector<metrics::Frame> out;
  for (const auto& s : run.samples) {
    if (s.t < from || s.t > to) continue;
    metrics::Frame f;
    f.t = s.t;
    for (const auto& r : s.robots) f.robots.push_back({r.id, {r.pose.x, r.pose.y, r.pose.theta}});
    f.target_present = s.ball.present;
    f.target = {s.ball.position.x, s.ball.position.y};
    f.target_velocity = {s.ball.velocity.x, s.ball.velocity.y};
    out.push_back(f);
  }
  return out;
}

}  // namespace cohort::target_loss_test
