// The `qos:` key of a connection: read, validated, defaulted from the message type, and merged
// per topic (the strongest).
#include <gtest/gtest.h>

#include "components/msgs/mode.h"
#include "framework/core/delivery.h"
#include "framework/graph/loader.h"
#include "tests/framework/test_components.h"

namespace cohort {
namespace {

/// A message whose type declares itself an event.
struct Alarm {
  static constexpr Delivery kDelivery = Delivery::Event;
  std::int32_t code = 0;
  COHORT_MESSAGE("cohort::test::Alarm", code)
};

class Siren : public Component {
 public:
  explicit Siren(Builder& b) : out_(b.output<Alarm>("out", "an alarm")) {}
  void step(Context& ctx) const override { ctx.write(out_).code = 1; }

 private:
  OutputPort<Alarm> out_;
};

class Listener : public Component {
 public:
  explicit Listener(Builder& b) : in_(b.input<Alarm>("in", "alarms", Need::Many)) {}
  void step(Context&) const override {}

 private:
  InputPort<Alarm> in_;
};

Registry registry() {
  Registry r = testing_components::make_registry();
  r.add<Siren>("siren", "publishes alarms");
  r.add<Listener>("listener", "reads alarms");
  return r;
}

GraphSpec load(const std::string& text, const LoadOptions& o = {}) {
  static const Registry reg = registry();
  Diagnostics d;
  auto s = load_graph_text(text, "inline.yaml", reg, o, d);
  std::string all;
  for (const auto& e : d.items()) all += e.str() + "\n";
  EXPECT_TRUE(s.has_value()) << all;
  return s ? *s : GraphSpec{};
}

TEST(Delivery, NamesRoundTripAndTheStrongestWins) {
  for (const Delivery d : {Delivery::State, Delivery::ReliableState, Delivery::Latched, Delivery::Event})
    EXPECT_EQ(parse_delivery(delivery_name(d)), d);
  EXPECT_FALSE(parse_delivery("reliable").has_value());
  EXPECT_EQ(delivery_names(), "state, reliable_state, latched, event");
  EXPECT_EQ(strongest(Delivery::Latched, Delivery::ReliableState), Delivery::Latched);
  EXPECT_EQ(strongest(Delivery::State, Delivery::Event), Delivery::Event);
}

TEST(Delivery, MessageTypesDeclareTheirDefault) {
  EXPECT_EQ(msg_type<Alarm>()->delivery, Delivery::Event);
  EXPECT_EQ(msg_type<msgs::Scalar>()->delivery, Delivery::State);
  EXPECT_EQ(msg_type<msgs::ModeSwitch>()->delivery, Delivery::Event);  // the mode switcher's events
  EXPECT_EQ(msg_type<msgs::Mode>()->delivery, Delivery::State);        // republished every step
}

TEST(Delivery, AConnectionCarriesItsKeyOrItsTypesDefault) {
  const GraphSpec g = load(R"(
components:
  - {name: a, type: constant}
  - {name: g, type: gain}
  - {name: h, type: gain}
  - {name: s, type: siren}
  - {name: l, type: listener}
connections:
  - {from: a.out, to: g.in, qos: reliable_state}
  - {from: a.out, to: h.in}
  - {from: s.out, to: l.in}
)");
  ASSERT_EQ(g.connections.size(), 3u);
  EXPECT_EQ(g.connections[0].delivery, Delivery::ReliableState);
  EXPECT_TRUE(g.connections[0].delivery_given);
  EXPECT_EQ(g.connections[1].delivery, Delivery::State);
  EXPECT_FALSE(g.connections[1].delivery_given);
  EXPECT_EQ(g.connections[2].delivery, Delivery::Event);  // Alarm's default
  // Per topic: the strongest of its connections; an output nobody here reads: its type's.
  EXPECT_EQ(g.delivery_of("a.out", *msg_type<msgs::Scalar>()), Delivery::ReliableState);
  EXPECT_EQ(g.delivery_of("s.out", *msg_type<Alarm>()), Delivery::Event);
  EXPECT_EQ(g.delivery_of("g.out", *msg_type<msgs::Scalar>()), Delivery::State);
  EXPECT_EQ(g.delivery_of("nobody.out", *msg_type<Alarm>()), Delivery::Event);
}

TEST(Delivery, AnExplicitKeyWeakensATypesDefaultAndExternalChannelsTakeTheirsToo) {
  LoadOptions o;
  o.external = ExternalChannels{"test", "", {{"far.out", "cohort::test::Alarm"}}};
  const GraphSpec g = load(R"(
external: [far.out]
components:
  - {name: s, type: siren}
  - {name: l, type: listener}
  - {name: m, type: listener}
connections:
  - {from: s.out, to: l.in, qos: state}
  - {from: far.out, to: m.in, qos: latched}
)",
                           o);
  EXPECT_EQ(g.delivery_of("s.out", *msg_type<Alarm>()), Delivery::State);
  ASSERT_EQ(g.external_connections.size(), 1u);
  EXPECT_EQ(g.delivery_of("far.out", *msg_type<Alarm>()), Delivery::Latched);
}

}  // namespace
}  // namespace cohort
