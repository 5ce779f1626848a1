// The formation data of a recording, found by message type rather than by topic name: the
// plant's TeamStates, BallTruth, Obstacles and Boxes, the estimators' TargetEstimate and MergedCovariance,
// the mode switchers' Mode and ModeSwitch, and the plant's CollisionLog.
//
// Several channels may carry the same type. TeamStates: the one published by the component that
// also publishes BallTruth (the plant; a link-dropout filter republishes states under another
// name), else "plant.states", else the first. CollisionLog likewise. Mode, ModeSwitch,
// TargetEstimate and MergedCovariance: every channel, keyed by the robot id inside the message.
#pragma once

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "components/msgs/boxes.h"
#include "components/msgs/merged.h"
#include "components/msgs/mode.h"
#include "components/msgs/robot.h"
#include "components/msgs/target.h"
#include "components/msgs/world.h"
#include "framework/record/mcap_reader.h"

namespace cohort::report {

/// A message with its log time.
template <class T>
struct Timed {
  double t = 0;  ///< log time [s]
  T msg;
};

struct RunData {
  double start_s = 0, end_s = 0;  ///< first and last log time of any message [s]
  std::string states_topic;       ///< "" when the recording has no TeamStates
  std::vector<Timed<msgs::TeamStates>> states;
  std::string ball_topic;
  std::vector<Timed<msgs::BallTruth>> ball;
  std::map<int, std::vector<Timed<msgs::TargetEstimate>>> estimates;  ///< by robot id
  std::map<int, std::vector<Timed<msgs::MergedCovariance>>> merged;   ///< by robot id
  std::map<int, std::vector<Timed<msgs::Mode>>> modes;                ///< by robot id
  std::vector<msgs::ModeSwitch> switches;                             ///< every event, by time
  std::string collisions_topic;                                       ///< "" when nothing records collisions
  msgs::CollisionLog collisions;  ///< the last log published (total 0 if none was)
  msgs::Obstacles obstacles;      ///< the plant's last published disc obstacles (none if not recorded)
  msgs::Boxes boxes;              ///< the plant's last published box obstacles (none if not recorded)
  std::vector<std::string> warnings;
};

/// Reads what the formation metrics need from `reader`; progress goes to `err` on long files.
RunData load_run(record::McapReader& reader, bool tty_progress, std::FILE* err);

}  // namespace cohort::report
