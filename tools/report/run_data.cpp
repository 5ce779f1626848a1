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

// The plant's channels chosen among those of each type; 0 where the recording has none.
struct PlantChannels {
  std::uint16_t ball = 0, states = 0, collisions = 0, obstacles = 0, boxes = 0;
};

// Chooses the plant's channels and names their topics in `d` (with a warning when several
// channels carry BallTruth).
PlantChannels choose_plant_channels(const record::McapReader& reader, RunData& d) {
  std::map<std::string, std::vector<const record::Channel*>> by_type;
  for (const auto& [id, c] : reader.channels()) by_type[schema_of(reader, c)].push_back(&c);
  auto all = [&](const char* type) { return by_type[type]; };

  PlantChannels p;
  const auto balls = all(msgs::BallTruth::kTypeName);
  p.ball = choose(balls, "", "plant.ball");
  const std::string plant = p.ball ? publisher(reader.channels().at(p.ball).topic) : std::string("plant");
  p.states = choose(all(msgs::TeamStates::kTypeName), plant, "plant.states");
  p.collisions = choose(all(msgs::CollisionLog::kTypeName), plant, "plant.collisions");
  p.obstacles = choose(all(msgs::Obstacles::kTypeName), plant, "plant.obstacles");
  p.boxes = choose(all(msgs::Boxes::kTypeName), plant, "plant.boxes");
  if (p.ball) d.ball_topic = reader.channels().at(p.ball).topic;
  if (p.states) d.states_topic = reader.channels().at(p.states).topic;
  if (p.collisions) d.collisions_topic = reader.channels().at(p.collisions).topic;
  if (balls.size() > 1) d.warnings.push_back("several BallTruth channels: using '" + d.ball_topic + "'");
  return p;
}

// What a channel's messages are read into.
enum class Kind { Skip, States, Ball, Estimate, Merged, Mode, Switch, Collisions, Obstacles, Boxes };

Kind kind_of(std::uint16_t id, const std::string& schema, const PlantChannels& p) {
  if (id == p.states) return Kind::States;
  if (id == p.ball) return Kind::Ball;
  if (id == p.collisions) return Kind::Collisions;
  if (id == p.obstacles) return Kind::Obstacles;
  if (id == p.boxes) return Kind::Boxes;
  if (schema == msgs::TargetEstimate::kTypeName) return Kind::Estimate;
  if (schema == msgs::MergedCovariance::kTypeName) return Kind::Merged;
  if (schema == msgs::Mode::kTypeName) return Kind::Mode;
  if (schema == msgs::ModeSwitch::kTypeName) return Kind::Switch;
  return Kind::Skip;
}

std::map<std::uint16_t, Kind> kinds_of(const record::McapReader& reader, const PlantChannels& p) {
  std::map<std::uint16_t, Kind> kind;
  for (const auto& [id, c] : reader.channels()) kind[id] = kind_of(id, schema_of(reader, c), p);
  return kind;
}

// Appends `m`, decoded and stamped with its log time `t` [s], to `out`; false when its bytes do not decode.
template <class T>
bool append(const record::Message& m, double t, std::vector<Timed<T>>& out) {
  Timed<T> e{t, {}};
  const bool ok = decode(m, e.msg);
  if (ok) out.push_back(e);
  return ok;
}

// The same into the series of the robot id inside the message.
template <class T>
bool append_by_robot(const record::Message& m, double t, std::map<int, std::vector<Timed<T>>>& out) {
  Timed<T> e{t, {}};
  const bool ok = decode(m, e.msg);
  if (ok) out[e.msg.robot_id].push_back(e);
  return ok;
}

// Reads one message of kind `k` logged at `t` [s] into `d`; false when its bytes do not decode.
bool read_message(const record::Message& m, Kind k, double t, RunData& d) {
  switch (k) {
    case Kind::Skip: return true;
    case Kind::States: return append(m, t, d.states);
    case Kind::Ball: return append(m, t, d.ball);
    case Kind::Collisions: return decode(m, d.collisions);
    case Kind::Obstacles: return decode(m, d.obstacles);
    case Kind::Boxes: return decode(m, d.boxes);
    case Kind::Estimate: return append_by_robot(m, t, d.estimates);
    case Kind::Merged: return append_by_robot(m, t, d.merged);
    case Kind::Mode: return append_by_robot(m, t, d.modes);
    case Kind::Switch: {
      msgs::ModeSwitch e;
      const bool ok = decode(m, e);
      if (ok) d.switches.push_back(e);
      return ok;
    }
  }
  return true;
}

// Reads every message into `d` by its channel's kind, and the first and last log time of any.
void read_messages(record::McapReader& reader, const std::map<std::uint16_t, Kind>& kind, bool tty_progress,
                   std::FILE* err, RunData& d) {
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
    if (k != kind.end() && !read_message(*m, k->second, t, d)) ++bad;
  }
  progress.finish();
  if (bad > 0) d.warnings.push_back(std::to_string(bad) + " messages did not decode and were skipped");
}

}  // namespace

RunData load_run(record::McapReader& reader, bool tty_progress, std::FILE* err) {
  RunData d;
  const PlantChannels plant = choose_plant_channels(reader, d);
  read_messages(reader, kinds_of(reader, plant), tty_progress, err, d);
  std::stable_sort(d.switches.begin(), d.switches.end(),
                   [](const msgs::ModeSwitch& a, const msgs::ModeSwitch& b) { return a.time < b.time; });
  if (d.states_topic.empty()) d.warnings.push_back("no TeamStates channel: no robot metrics");
  return d;
}

}  // namespace cohort::report
