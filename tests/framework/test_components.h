// Components used only by the framework tests.
#pragma once

#include "components/msgs/geometry.h"
#include "components/msgs/scalar.h"
#include "framework/core/context.h"
#include "framework/core/registry.h"

namespace cohort {
void register_basic(Registry& r);

namespace testing_components {

enum class Pace { Fast, Slow };

/// A component with one parameter of every kind and a cross-parameter rule.
class Widget : public Component {
 public:
  explicit Widget(Builder& b)
      : in_(b.input<msgs::Pose2>("pose_in", "a pose", Need::Optional)),
        out_(b.output<msgs::Pose2>("pose", "the first pose")),
        count_(b.integer("count").range(1, 10).doc("number of poses").required()),
        speed_(b.real("speed").unit("m/s").range(0, 5).doc("speed limit").def(1.0)) {
    b.choice<Pace>("mode")
        .option("fast", Pace::Fast)
        .option("slow", Pace::Slow)
        .doc("how to go")
        .def(Pace::Fast);
    b.flag("verbose").doc("say more").def(false);
    poses_ =
        b.table("poses").columns(3).unit("x m, y m, theta rad").range(-100, 100).doc("poses").def(Table{});
    if (!poses_.empty() && static_cast<std::int64_t>(poses_.size()) != count_)
      b.problem("poses",
                "has " + std::to_string(poses_.size()) + " rows but count is " + std::to_string(count_));
    b.rate(10);
  }
  void step(Context& ctx) const override {
    msgs::Pose2& p = ctx.write(out_);
    if (!poses_.empty()) p = {poses_[0][0], poses_[0][1], poses_[0][2]};
    p.x += speed_ * ctx.time();
  }

 private:
  InputPort<msgs::Pose2> in_;
  OutputPort<msgs::Pose2> out_;
  std::int64_t count_;
  double speed_;
  Table poses_;
};

inline Registry make_registry() {
  Registry r;
  register_basic(r);
  r.add<Widget>("widget", "test widget");
  return r;
}

}  // namespace testing_components
}  // namespace cohort
