// The live graph channel's parts: counts and rates per topic, staleness, the message and its
// schema, a graph described with every parameter, the feed through a seek, and the run control's
// seek service.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>

#include "framework/core/component.h"
#include "framework/core/context.h"
#include "framework/core/msg.h"
#include "framework/core/msg_type.h"
#include "framework/core/registry.h"
#include "framework/live/graph_info.h"
#include "framework/live/graph_json.h"
#include "framework/live/graph_schema.h"
#include "framework/live/json_value.h"
#include "framework/live/live_feed.h"
#include "framework/live/run_control.h"
#include "framework/live/topic_counts.h"

namespace cohort::live {
namespace {

constexpr std::int64_t kMs = 1000000;

struct Value {
  double v = 0;
  COHORT_MESSAGE("cohort::test::Value", v)
};

class Source : public Component {
 public:
  explicit Source(Builder& b)
      : out_(b.output<Value>("out", "a value")),
        k_(b.real("k").doc("gain").def(0.1)),
        n_(b.integer("n").doc("count").def(3)),
        on_(b.flag("on").doc("on").def(true)),
        xs_(b.reals("xs").doc("list").def({1.5, -2})) {
    b.rate(100);
    b.feedthrough(false);
  }
  void step(Context& ctx) const override {
    ctx.write(out_).v = k_ * static_cast<double>(n_) + (on_ ? xs_[0] : 0);
  }

 private:
  OutputPort<Value> out_;
  double k_;
  std::int64_t n_;
  bool on_;
  std::vector<double> xs_;
};

class Sink1 : public Component {
 public:
  explicit Sink1(Builder& b) : in_(b.input<Value>("in", "a value")) { b.rate(10); }
  void step(Context&) const override {}

 private:
  InputPort<Value> in_;
};

JsonValue parse(const std::string& text) {
  JsonValue v;
  std::string error;
  EXPECT_TRUE(parse_json(text, v, error)) << error << "\n" << text.substr(0, 300);
  return v;
}

TEST(LiveTopicCounts, RatesOverTheLastWholeSecondOfSimulatedTime) {
  TopicCounts c;
  c.resize(2);
  c.reset(0);
  for (std::int64_t t = 0; t <= 2500 * kMs; t += 10 * kMs) c.count(0, t);   // 100 Hz
  for (std::int64_t t = 0; t <= 2500 * kMs; t += 100 * kMs) c.count(1, t);  // 10 Hz
  std::vector<TopicCounts::Summary> s;
  c.summarize(2505 * kMs, s);
  EXPECT_EQ(s[0].count, 251u);
  EXPECT_EQ(s[0].last_ns, 2500 * kMs);
  EXPECT_EQ(s[0].window_ns, 1000 * kMs);
  EXPECT_DOUBLE_EQ(s[0].rate_hz(), 100.0);
  EXPECT_DOUBLE_EQ(s[1].rate_hz(), 10.0);
  c.summarize(350 * kMs, s);  // less than a second since the start: the whole buckets there are
  EXPECT_EQ(s[0].window_ns, 300 * kMs);
  c.reset(1250 * kMs);  // counting from inside a bucket: that bucket is not whole
  for (std::int64_t t = 1250 * kMs; t <= 1600 * kMs; t += 10 * kMs) c.count(0, t);
  c.summarize(1605 * kMs, s);
  EXPECT_EQ(s[0].window_ns, 300 * kMs);
  EXPECT_DOUBLE_EQ(s[0].rate_hz(), 100.0);
  EXPECT_EQ(s[1].count, 0u);
  EXPECT_EQ(s[1].last_ns, -1);
}

TEST(LiveGraphJson, StaleAfterThreeOfItsIntervals) {
  EXPECT_FALSE(stale(100 * kMs, 10, 120 * kMs, 10 * kMs, 0));
  EXPECT_TRUE(stale(100 * kMs, 10, 130 * kMs, 10 * kMs, 0));
  EXPECT_FALSE(stale(-1, 0, 20 * kMs, 10 * kMs, 0));
  EXPECT_TRUE(stale(-1, 0, 30 * kMs, 10 * kMs, 0));
  EXPECT_FALSE(stale(-1, 0, 5000 * kMs, 0, 0));  // a producer outside the graph: unknown period
  // Once a second from a 100 Hz producer (obstacles): stale after 3 s of silence, not 30 ms.
  EXPECT_FALSE(stale(4000 * kMs, 4, 6900 * kMs, 10 * kMs, 0));
  EXPECT_TRUE(stale(4000 * kMs, 4, 7000 * kMs, 10 * kMs, 0));
}

GraphSpec two_components() {
  GraphSpec g;
  g.file = "g.yaml";
  g.clock.step_ns = kMs;
  g.components.push_back({"src", "source", 100, "robot_1", {{"n", std::int64_t{7}}}, {}});
  g.components.push_back({"snk", "sink", 10, "", {}, {}});
  g.connections.push_back({"src", "out", "snk", "in", {}});
  g.external_connections.push_back({"plant", "states", "snk", "in", {}});
  return g;
}

TEST(LiveGraphJson, TheMessageFollowsItsSchemaWithEveryParameterFilledIn) {
  Registry reg;
  reg.add<Source>("source", "");
  reg.add<Sink1>("sink", "");
  GraphInfo info = describe_graph(two_components(), reg);
  FeedTopic t;
  t.name = "src.out";
  t.schema_name = "cohort::test::Value";
  FeedTopic ext = t;
  ext.name = "plant.states";
  describe_topics(info, {t, ext});
  ASSERT_EQ(info.topics.size(), 2u);
  EXPECT_EQ(info.topics[0].period_ns, 10 * kMs);
  EXPECT_EQ(info.topics[1].period_ns, 0);  // produced outside the graph

  RunSnapshot snap;
  snap.taken = true;
  snap.time_ns = 1000 * kMs;
  snap.topics.resize(2);
  snap.topics[0].count = 101;
  snap.topics[0].last_ns = 1000 * kMs;
  snap.topics[0].window_count = 100;
  snap.topics[0].window_ns = 1000 * kMs;
  snap.topics[0].dropped = 1;
  snap.components.resize(2);
  snap.components[0].steps = 101;
  snap.components[0].warnings = {{"too \"hot\"", 3}};
  snap.dropped = {2, 0};
  std::vector<std::uint64_t> client_dropped = {4, 0};
  GraphMessageParts parts;
  parts.graph = &info;
  parts.snapshot = &snap;
  parts.state.paused = true;
  parts.state.rate = 0.5;
  parts.client_dropped = &client_dropped;
  parts.replay = std::make_pair(std::int64_t{0}, 60000 * kMs);
  const JsonValue m = parse(graph_message_json(parts));

  EXPECT_EQ(m.get("time_ns")->number, 1e9);
  EXPECT_EQ(m.get("paused")->boolean, true);
  EXPECT_EQ(m.get("rate")->number, 0.5);
  EXPECT_EQ(m.get("graph_file")->text, "g.yaml");
  const JsonValue& src = m.get("components")->items.at(0);
  EXPECT_EQ(src.get("process")->text, "robot_1");
  EXPECT_EQ(src.get("feedthrough")->boolean, false);
  EXPECT_EQ(src.get("rate_hz")->number, 100);
  const JsonValue* p = src.get("params");
  EXPECT_EQ(p->get("k")->number, 0.1);  // the default, written as it reads back
  EXPECT_EQ(p->get("n")->number, 7);    // as the graph set it
  EXPECT_EQ(p->get("on")->boolean, true);
  ASSERT_EQ(p->get("xs")->items.size(), 2u);
  EXPECT_EQ(src.get("outputs")->items.at(0).get("topic")->text, "src.out");
  EXPECT_EQ(src.get("steps")->number, 101);
  EXPECT_EQ(src.get("warnings")->items.at(0).get("text")->text, "too \"hot\"");
  EXPECT_EQ(src.get("warnings")->items.at(0).get("count")->number, 3);
  const auto& conns = m.get("connections")->items;
  ASSERT_EQ(conns.size(), 2u);
  EXPECT_EQ(conns[1].get("from")->text, "plant.states");
  EXPECT_EQ(conns[1].get("to")->text, "snk.in");
  const JsonValue& topic = m.get("topics")->items.at(0);
  EXPECT_EQ(topic.get("count")->number, 101);
  EXPECT_EQ(topic.get("rate_hz")->number, 100);
  EXPECT_EQ(topic.get("stale")->boolean, false);
  EXPECT_EQ(topic.get("dropped")->number, 1 + 2 + 4);  // feed, others, clients
  EXPECT_EQ(m.get("topics")->items.at(1).get("last_ns")->number, -1);
  EXPECT_EQ(m.get("replay")->get("end_ns")->number, 6e10);
  // The schema is JSON and names what the message holds.
  const JsonValue schema = parse(graph_json_schema());
  for (const auto& [key, value] : m.fields) EXPECT_NE(schema.get("properties")->get(key), nullptr) << key;
}

TEST(LiveFeedSeek, HandsOffOnlyTheLatestOfEachTopicAtTheEnd) {
  LiveFeed feed;
  auto slot = msg_type<Value>()->make_slot(msg_type<Value>());
  Topic t{"src.out", 0, 0, 0, msg_type<Value>(), slot.get()};
  feed.on_subscribe(t);
  FeedTopic raw;
  raw.name = "rec.raw";
  const int r = feed.add_channel(raw);
  EXPECT_EQ(r, 1);
  feed.want(0, 1);
  feed.want(r, 1);
  feed.begin_seek();
  const std::uint8_t bytes[] = {1, 2, 3};
  for (int i = 1; i <= 5; ++i) {
    static_cast<Value*>(slot->data)->v = i;
    slot->stamp_ns = i * kMs;
    ++slot->seq;
    feed.on_sample(t, *slot);
    feed.push(r, i * kMs, bytes, static_cast<std::size_t>(i % 3 + 1));
  }
  FeedBatch b;
  feed.take(b);
  EXPECT_TRUE(b.samples.empty());
  feed.end_seek();
  feed.take(b);
  ASSERT_EQ(b.samples.size(), 2u);
  EXPECT_EQ(b.samples[0].stamp_ns, 5 * kMs);
  EXPECT_EQ(b.samples[1].topic, r);
  EXPECT_EQ(b.samples[1].size, 3u);  // the latest message, as it was pushed
  std::vector<TopicCounts::Summary> s;
  feed.summarize(5 * kMs, s);
  EXPECT_EQ(s[0].count, 5u);  // counted all the same
  feed.on_rewind();
  feed.summarize(5 * kMs, s);
  EXPECT_EQ(s[0].count, 0u);
}

TEST(LiveRunControlSeek, SeeksWithinTheRangeAndAnswersWhenDone) {
  RunControl c(1.0, false, nullptr);
  std::string error;
  EXPECT_EQ(c.seek(0, error), 0u);  // not a replay
  c.allow_seek(0, 10 * kMs, "no going back");
  EXPECT_EQ(c.seek(-1, error), 0u);
  EXPECT_NE(error.find("outside"), std::string::npos);
  EXPECT_EQ(c.seek(11 * kMs, error), 0u);
  double rate = 1;
  c.pause();
  std::uint64_t ticket = 0;
  std::thread asker([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    ticket = c.seek(5 * kMs, error);
  });
  const GateAction a = c.before_tick(kMs, rate);  // paused: the seek wakes it
  asker.join();
  ASSERT_TRUE(a.seek_ns);
  EXPECT_EQ(*a.seek_ns, 5 * kMs);
  EXPECT_TRUE(c.seeking());
  EXPECT_FALSE(c.seek_finished(ticket));
  c.seek_done(5 * kMs);
  EXPECT_TRUE(c.seek_finished(ticket));
  EXPECT_EQ(c.now_ns(), 5 * kMs);
  EXPECT_EQ(c.state().paused, true);
  EXPECT_EQ(c.seek(2 * kMs, error), 0u);  // behind, and going back is refused here
  EXPECT_EQ(error, "no going back");
  EXPECT_GT(c.seek(8 * kMs, error), ticket);
  c.resume();
  EXPECT_EQ(*c.before_tick(6 * kMs, rate).seek_ns, 8 * kMs);
}

}  // namespace
}  // namespace cohort::live
