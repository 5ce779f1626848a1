#include "components/mode_switch/link_dropout.h"

#include <limits>

namespace cohort {
namespace {

constexpr double kNever = std::numeric_limits<double>::max();

bool silent(double t, double at, double until) {
  return t >= at && t < until;
}

}  // namespace

TeamDropout::TeamDropout(Builder& b)
    : in_(b.input<msgs::TeamStates>("states", "the team's states (named as the plant's output)")),
      out_(b.output<msgs::TeamStates>("states", "the same, without the silent robot's news")),
      last_(b.state<msgs::RobotState>("last", {}, "the silent robot's last relayed state")) {
  b.doc(
      "Relays team states; robot `robot` falls silent on [at, until) (left out, or frozen at its last "
      "state).");
  b.rate(100);
  b.feedthrough(true);
  robot_ = static_cast<std::int32_t>(
      b.integer("robot").range(1, 1000).doc("the robot that falls silent").required());
  at_ = b.real("at").unit("s").range(0.0, kNever).doc("when it falls silent").required();
  until_ =
      b.real("until").unit("s").range(0.0, kNever).doc("when it is heard again (default: never)").def(kNever);
  freeze_ = b.choice<bool>("style")
                .option("drop", false)
                .option("freeze", true)
                .doc("drop: leave its entry out; freeze: repeat its last state")
                .def(false);
  if (until_ <= at_) b.problem("until", "must be later than `at`");
}

void TeamDropout::step(Context& ctx) const {
  const msgs::TeamStates* in = ctx.get(in_);
  if (!in) return;
  msgs::RobotState& last = ctx.state(last_);
  const bool quiet = silent(ctx.time(), at_, until_);
  msgs::TeamStates out;
  for (const auto& r : in->robots) {
    if (r.id != robot_) {
      out.robots.push_back(r);
    } else if (!quiet) {
      last = r;
      out.robots.push_back(r);
    } else if (freeze_ && last.id == robot_) {
      out.robots.push_back(last);
    }
  }
  ctx.publish(out_, out);
}

CmdDropout::CmdDropout(Builder& b)
    : in_(b.input<msgs::BodyVelocity>(
          "commands", "the robot's controllers' commands (named as the plant's input)", Need::Many)),
      out_(b.output<msgs::BodyVelocity>("commands", "the same, none while silent")),
      seen_(b.state<std::uint64_t>("seen", 0, "publish counts summed over the inputs at the last relay")) {
  b.doc("Relays velocity commands, none on [at, until).");
  b.rate(100);
  b.feedthrough(true);
  at_ = b.real("at").unit("s").range(0.0, kNever).doc("when the commands stop").required();
  until_ = b.real("until").unit("s").range(0.0, kNever).doc("when they resume (default: never)").def(kNever);
  if (until_ <= at_) b.problem("until", "must be later than `at`");
}

void CmdDropout::step(Context& ctx) const {
  // Each command is relayed once, as its producer published it; publish counts are summed over
  // the connections so that a new sample on any of them is noticed.
  std::uint64_t& seen = ctx.state(seen_);
  std::uint64_t total = 0;
  const msgs::BodyVelocity* newest = nullptr;
  std::int64_t newest_ns = -1;
  for (std::size_t k = 0; k < ctx.count(in_); ++k) {
    const Sample<msgs::BodyVelocity> s = ctx.sample(in_, k);
    if (!s) continue;
    total += s.seq;
    if (s.stamp_ns > newest_ns) newest = s.value, newest_ns = s.stamp_ns;
  }
  if (total == seen) return;
  seen = total;
  if (newest && !silent(ctx.time(), at_, until_)) ctx.publish(out_, *newest);
}

}  // namespace cohort
