#include "tests/report/fixture_recording.h"

#include <cmath>
#include <vector>

#include "components/msgs/boxes.h"
#include "components/msgs/merged.h"
#include "components/msgs/mode.h"
#include "components/msgs/robot.h"
#include "components/msgs/target.h"
#include "components/msgs/world.h"
#include "framework/record/mcap_writer.h"

namespace cohort::report::testing {

namespace {

constexpr double kPi = 3.14159265358979323846;

template <class T>
void put(record::McapWriter& w, std::uint16_t ch, double t, const T& msg) {
  std::vector<std::uint8_t> bytes;
  encode_cdr(msg, bytes);
  const auto ns = static_cast<std::uint64_t>(std::llround(t * 1e9));
  w.write(ch, ns, ns, bytes.data(), bytes.size());
}

msgs::RobotState robot(int id, double x, double y, double theta, double t) {
  msgs::RobotState r;
  r.id = id;
  r.pose = {x, y, theta};
  r.velocity = {0.1 * id, 0.0, 0.0};
  r.stamp = t;
  return r;
}

}  // namespace

void write_fixture(const std::string& path, bool follow) {
  record::WriterOptions opt;
  opt.compression = record::Compression::Lz4;
  record::McapWriter w(path, opt);
  const auto states = w.add_channel("plant.states", msg_type<msgs::TeamStates>());
  const auto ball = w.add_channel("plant.ball", msg_type<msgs::BallTruth>());
  const auto decoy = w.add_channel("dropout.states", msg_type<msgs::TeamStates>());
  const auto merged1 = w.add_channel("estimator_1.merged", msg_type<msgs::MergedCovariance>());
  const auto merged2 = w.add_channel("estimator_2.merged", msg_type<msgs::MergedCovariance>());
  const auto collisions = w.add_channel("plant.collisions", msg_type<msgs::CollisionLog>());
  const auto obstacles = w.add_channel("plant.obstacles", msg_type<msgs::Obstacles>());
  const auto boxes = w.add_channel("plant.boxes", msg_type<msgs::Boxes>());
  const auto blob_schema = w.add_schema("foo::Blob", "jsonschema", "{\"type\": \"object\"}");
  const auto blob = w.add_channel(blob_schema, "custom.blob", "json");

  const double xy[5][3][2] = {{{3, 0}, {0, 3}, {0, -3}},
                              {{2, 0}, {0.5, 1.0}, {0, -3}},
                              {{1.5, 0.4}, {1.5, 0.9}, {0, -2.5}},
                              {{1.25, 0}, {0, 1.4}, {0, -2}},
                              {{1.2, 0}, {0, 1.25}, {0, -2}}};
  const double heading[3] = {kPi, kHeading2, kPi / 2};
  for (int k = 0; k < 5; ++k) {
    const double t = k;
    msgs::TeamStates s, far;
    for (int i = 0; i < 3; ++i) {
      s.robots.push_back(robot(i + 1, xy[k][i][0], xy[k][i][1], heading[i], t));
      far.robots.push_back(robot(i + 1, 50.0 + i, 50.0, 0.0, t));
    }
    put(w, states, t, s);
    put(w, decoy, t, far);
    msgs::BallTruth b;
    b.position = {0, 0};
    b.velocity = {1, 0};
    b.stamp = t;
    put(w, ball, t, b);
  }
  msgs::MergedCovariance m;
  m.robot_id = 1;
  m.observers = 0;
  put(w, merged1, 0.0, m);
  m.observers = 3;
  m.covariance = {1e-3, 0, 6e-3};
  m.det = 6e-6;
  put(w, merged1, 1.0, m);
  m.det = 5.5e-7;
  put(w, merged1, 4.0, m);
  m.robot_id = 2;
  m.det = 1.0;
  put(w, merged2, 1.0, m);

  msgs::CollisionLog log;
  log.total = 1;
  log.recent.push_back({1, 2, 2.0, 0.5});
  put(w, collisions, 2.0, log);

  msgs::Obstacles discs;
  discs.discs.push_back({{5.0, 5.0}, 0.5});
  put(w, obstacles, 0.0, discs);
  msgs::Boxes box;
  box.items.push_back({{-4.0, 4.0}, 2.0, 1.0, kPi / 2});
  put(w, boxes, 0.0, box);

  const std::string text = "{\"a\": 1}";
  w.write(blob, 1'000'000'000, 1'000'000'000, text.data(), text.size());
  w.write(blob, 3'000'000'000, 3'000'000'000, text.data(), text.size());

  if (follow) {
    std::uint16_t mode_ch[3], switch_ch[3];
    for (int i = 0; i < 3; ++i) {
      const std::string n = "mode_switch_" + std::to_string(i + 1);
      mode_ch[i] = w.add_channel(n + ".mode", msg_type<msgs::Mode>());
      switch_ch[i] = w.add_channel(n + ".switches", msg_type<msgs::ModeSwitch>());
    }
    for (int k = 0; k < 5; ++k)
      for (int i = 0; i < 3; ++i) {
        msgs::Mode md;
        md.robot_id = i + 1;
        md.formation = k >= 3 ? msgs::FormationMode::Follow : msgs::FormationMode::Track;
        md.leader_id = k >= 3 ? 2 : 0;
        md.stamp = k;
        put(w, mode_ch[i], k, md);
      }
    for (int i = 0; i < 3; ++i) {
      msgs::ModeSwitch sw;
      sw.robot_id = i + 1;
      sw.time = 2.5;
      sw.from = msgs::FormationMode::Track;
      sw.to = msgs::FormationMode::Follow;
      sw.leader_id = 2;
      sw.reason = "target lost";
      put(w, switch_ch[i], 2.5, sw);
    }
  }
  w.finish();
}

}  // namespace cohort::report::testing
