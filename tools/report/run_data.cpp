#include "tools/report/run_data.h"

#include <algorithm>

#include "framework/core/serialize.h"
#include "tools/report/read_progress.h"

namespace cohort::report {

namespace {

std::string schema_of(const record::McapReader& r, const record::Channel& c) {
  const auto s = r.schemas().find(c.schema_id);
  if (s == r.schemas().end() || s->second.encoding != "omgidl" || c.message_encoding != "cdr") return "";
  return s->second.name;
}

// "plant.states" -> "plant": the publishing component of a topic named instance.port.
std::string publisher(const std::string& topic) {
  const auto dot = topic.rfind('.');
  return dot == std::string::npos ? topic : topic.substr(0, dot);
}

// Among channels of one type, the one published by `preferred` (the plant), else the one named
// `fallback`, else the first; 0 when there is none.
std::uint16_t choose(const std::vector<const record::Channel*>& cs, const std::string& preferred,
                     const std::string& fallback) {
  if (cs.empty()) return 0;
  for (const auto* c : cs)
    if (!preferred.empty() && publisher(c->topic) == preferred) return c->id;
  for (const auto* c : cs)
    if (c->topic == fallback) return c->id;
  return cs.front()->id;
}

template <class T>
bool decode(const record::Message& m, T& out) {
  out = T{};
  return cohort::decode_cdr(m.data, m.size, out);
}

}  // namespace

RunData load_run(record::McapReader& reader, bool tty_progress, std::FILE* err) {
  RunData d;
  std::map<std::string, std::vector<const record::Channel*>> by_type;
  for (const auto& [id, c] : reader.channels()) by_type[schema_of(reader, c)].push_back(&c);
  auto all = [&](const char* type) { return by_type[type]; };

  const auto balls = all(msgs::BallTruth::kTypeName);
  const std::uint16_t ball_id = choose(balls, "", "plant.ball");
  const std::string plant = ball_id ? publisher(reader.channels().at(ball_id).topic) : std::string("plant");
  const std::uint16_t states_id = choose(all(msgs::TeamStates::kTypeName), plant, "plant.states");
  const std::uint16_t collisions_id = choose(all(msgs::CollisionLog::kTypeName), plant, "plant.collisions");
  const std::uint16_t obstacles_id = choose(all(msgs::Obstacles::kTypeName), plant, "plant.obstacles");
  const std::uint16_t boxes_id = choose(all(msgs::Boxes::kTypeName), plant, "plant.boxes");
  if (ball_id) d.ball_topic = reader.channels().at(ball_id).topic;
  if (states_id) d.states_topic = reader.channels().at(states_id).topic;
  if (collisions_id) d.collisions_topic = reader.channels().at(collisions_id).topic;
  if (balls.size() > 1) d.warnings.push_back("several BallTruth channels: using '" + d.ball_topic + "'");

  enum class Kind { Skip, States, Ball, Estimate, Merged, Mode, Switch, Collisions, Obstacles, Boxes };
  std::map<std::uint16_t, Kind> kind;
  for (const auto& [id, c] : reader.channels()) {
    const std::string s = schema_of(reader, c);
    Kind k = Kind::Skip;
    if (id == states_id)
      k = Kind::States;
    else if (id == ball_id)
      k = Kind::Ball;
    else if (id == collisions_id)
      k = Kind::Collisions;
    else if (id == obstacles_id)
      k = Kind::Obstacles;
    else if (id == boxes_id)
      k = Kind::Boxes;
    else if (s == msgs::TargetEstimate::kTypeName)
      k = Kind::Estimate;
    else if (s == msgs::MergedCovariance::kTypeName)
      k = Kind::Merged;
    else if (s == msgs::Mode::kTypeName)
      k = Kind::Mode;
    else if (s == msgs::ModeSwitch::kTypeName)
      k = Kind::Switch;
    kind[id] = k;
  }

  const auto& stats = reader.statistics();
  d.start_s = static_cast<double>(stats.message_start_time) * 1e-9;
  d.end_s = static_cast<double>(stats.message_end_time) * 1e-9;
  std::size_t bad = 0;
  bool any = false;
  ReadProgress progress("reading", stats.message_count, tty_progress, err);
  auto cursor = reader.messages();
  while (const record::Message* m = cursor.next()) {
    progress.tick();
    const double t = static_cast<double>(m->log_time) * 1e-9;
    if (!any) d.start_s = t;
    any = true;
    d.end_s = std::max(d.end_s, t);
    const auto k = kind.find(m->channel_id);
    if (k == kind.end()) continue;
    bool ok = true;
    switch (k->second) {
      case Kind::Skip: break;
      case Kind::States: {
        Timed<msgs::TeamStates> e{t, {}};
        if ((ok = decode(*m, e.msg))) d.states.push_back(e);
        break;
      }
      case Kind::Ball: {
        Timed<msgs::BallTruth> e{t, {}};
        if ((ok = decode(*m, e.msg))) d.ball.push_back(e);
        break;
      }
      case Kind::Collisions: ok = decode(*m, d.collisions); break;
      case Kind::Obstacles: ok = decode(*m, d.obstacles); break;
      case Kind::Boxes: ok = decode(*m, d.boxes); break;
      case Kind::Estimate: {
        Timed<msgs::TargetEstimate> e{t, {}};
        if ((ok = decode(*m, e.msg))) d.estimates[e.msg.robot_id].push_back(e);
        break;
      }
      case Kind::Merged: {
        Timed<msgs::MergedCovariance> e{t, {}};
        if ((ok = decode(*m, e.msg))) d.merged[e.msg.robot_id].push_back(e);
        break;
      }
      case Kind::Mode: {
        Timed<msgs::Mode> e{t, {}};
        if ((ok = decode(*m, e.msg))) d.modes[e.msg.robot_id].push_back(e);
        break;
      }
      case Kind::Switch: {
        msgs::ModeSwitch e;
        if ((ok = decode(*m, e))) d.switches.push_back(e);
        break;
      }
    }
    if (!ok) ++bad;
  }
  progress.finish();
  if (bad > 0) d.warnings.push_back(std::to_string(bad) + " messages did not decode and were skipped");
  std::stable_sort(d.switches.begin(), d.switches.end(),
                   [](const msgs::ModeSwitch& a, const msgs::ModeSwitch& b) { return a.time < b.time; });
  if (d.states_topic.empty()) d.warnings.push_back("no TeamStates channel: no robot metrics");
  return d;
}

}  // namespace cohort::report
