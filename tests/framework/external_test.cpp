// Data into and out of a running graph: where an external channel's samples appear within a tick
// (framework/core/io.h), and what sinks receive.
#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "components/msgs/scalar.h"
#include "framework/core/context.h"
#include "framework/exec/executor.h"
#include "framework/graph/loader.h"

using namespace cohort;

namespace {

/// Publishes the stamp [ns] of the input sample it reads (-1: none yet), with or without direct
/// feedthrough.
template <bool kFeedthrough>
class Probe : public Component {
 public:
  explicit Probe(Builder& b)
      : in_(b.input<msgs::Scalar>("in", "anything")),
        seen_(b.output<msgs::Scalar>("seen", "stamp read [ns]")) {
    b.feedthrough(kFeedthrough);
  }
  void step(Context& ctx) const override {
    const auto s = ctx.sample(in_);
    ctx.write(seen_).value = s ? static_cast<double>(s.stamp_ns) : -1.0;
  }

 private:
  InputPort<msgs::Scalar> in_;
  OutputPort<msgs::Scalar> seen_;
};

const Registry& registry() {
  static const Registry reg = [] {
    Registry r;
    r.add<Probe<true>>("probe", "feedthrough probe");
    r.add<Probe<false>>("late_probe", "probe without feedthrough");
    return r;
  }();
  return reg;
}

/// Stages value k stamped `stamps[k]` when the tick reaches it.
class ScriptedSource final : public Source {
 public:
  ScriptedSource(Inlet& inlet, std::vector<std::int64_t> stamps)
      : inlet_(inlet), stamps_(std::move(stamps)) {}
  void advance_to(std::int64_t now_ns) override {
    while (next_ < stamps_.size() && stamps_[next_] <= now_ns) {
      static_cast<msgs::Scalar*>(inlet_.staged->data)->value = static_cast<double>(next_);
      inlet_.staged->stamp_ns = stamps_[next_++];
      ++inlet_.staged->seq;
    }
  }
  bool rewind(std::int64_t) override {
    next_ = 0;
    return rewindable;
  }
  bool rewindable = true;

 private:
  Inlet& inlet_;
  std::vector<std::int64_t> stamps_;
  std::size_t next_ = 0;
};

GraphSpec probes_graph() {
  ExternalChannels provider{"the test source", "", {{"src.out", "cohort::msgs::Scalar"}}};
  LoadOptions o;
  o.external = provider;
  Diagnostics d;
  auto spec = load_graph_text(R"(
clock: {step: 0.001, duration: 0.003}
external: [src.out]
components:
  - {name: now, type: probe}
  - {name: late, type: late_probe}
connections:
  - {from: src.out, to: now.in}
  - {from: src.out, to: late.in}
)",
                              "inline.yaml", registry(), o, d);
  EXPECT_TRUE(spec) << (d.items().empty() ? "" : d.items()[0].str());
  return spec ? *spec : GraphSpec{};
}

/// What each probe read at each tick [ms -> stamp read, ns].
std::map<std::string, std::vector<double>> run_probes(const GraphSpec& spec,
                                                      std::vector<std::int64_t> stamps) {
  Executor ex(spec, registry());
  Inlet* in = ex.inlet("src.out");
  EXPECT_NE(in, nullptr);
  EXPECT_EQ(ex.inlet("src.other"), nullptr);
  ScriptedSource source(*in, std::move(stamps));
  ex.add_source(source);
  std::map<std::string, std::vector<double>> seen;
  for (const Topic& t : ex.topics())
    ex.subscribe(t.index, [&seen](const Topic& topic, const Slot& s) {
      seen[topic.name].push_back(static_cast<const msgs::Scalar*>(s.data)->value);
    });
  ex.run({});
  return seen;
}

constexpr std::int64_t kMs = 1'000'000;

}  // namespace

TEST(External, AProducerStepsLikeAComponentWithFeedthroughByDefault) {
  const auto seen = run_probes(probes_graph(), {0, 1 * kMs, 2 * kMs, 3 * kMs});
  // A consumer with feedthrough steps after the producer: the sample of this tick.
  EXPECT_EQ(seen.at("now.seen"), (std::vector<double>{0, 1 * kMs, 2 * kMs, 3 * kMs}));
  // A consumer without it steps first: the sample of the previous tick.
  EXPECT_EQ(seen.at("late.seen"), (std::vector<double>{-1, 0, 1 * kMs, 2 * kMs}));
}

TEST(External, AProducerWithoutFeedthroughStepsAtItsPositionInFileOrder) {
  GraphSpec spec = probes_graph();
  spec.external[0].feedthrough = false;
  spec.external[0].position = 1;  // before `late`, the second component
  auto seen = run_probes(spec, {0, 1 * kMs, 2 * kMs, 3 * kMs});
  EXPECT_EQ(seen.at("late.seen"), (std::vector<double>{0, 1 * kMs, 2 * kMs, 3 * kMs}));
  EXPECT_EQ(seen.at("now.seen"), (std::vector<double>{0, 1 * kMs, 2 * kMs, 3 * kMs}));
  spec.external[0].position = 2;  // after it
  seen = run_probes(spec, {0, 1 * kMs, 2 * kMs, 3 * kMs});
  EXPECT_EQ(seen.at("late.seen"), (std::vector<double>{-1, 0, 1 * kMs, 2 * kMs}));
}

TEST(External, ASampleStampedBetweenTicksIsSeenByEveryConsumerOfTheNextTick) {
  const auto seen = run_probes(probes_graph(), {kMs / 2, 2 * kMs});
  EXPECT_EQ(seen.at("now.seen"), (std::vector<double>{-1, kMs / 2, 2 * kMs, 2 * kMs}));
  EXPECT_EQ(seen.at("late.seen"), (std::vector<double>{-1, kMs / 2, kMs / 2, 2 * kMs}));
}

TEST(External, SinksAreToldOfEachTopicAndReceiveEveryPublish) {
  struct Counting final : Sink {
    std::vector<std::string> subscribed;
    std::map<std::string, int> samples;
    void on_subscribe(const Topic& t) override { subscribed.push_back(t.name); }
    void on_sample(const Topic& t, const Slot& s) override {
      EXPECT_EQ(&s, t.slot);  // the producer's own slot: copy what you keep
      ++samples[t.name];
    }
  } sink;
  Executor ex(probes_graph(), registry());
  ScriptedSource source(*ex.inlet("src.out"), {0});
  ex.add_source(source);
  EXPECT_EQ(ex.subscribe(sink, [](const Topic& t) { return t.name == "late.seen"; }), 1u);
  ex.run({});
  EXPECT_EQ(sink.subscribed, (std::vector<std::string>{"late.seen"}));
  EXPECT_EQ(sink.samples, (std::map<std::string, int>{{"late.seen", 4}}));
}

TEST(External, ExternalChannelsAreTopicsSinksSubscribeTo) {
  Executor ex(probes_graph(), registry());
  ScriptedSource source(*ex.inlet("src.out"), {0, 2 * kMs});
  ex.add_source(source);
  ASSERT_EQ(ex.external_topics().size(), 1u);
  const Topic& t = ex.external_topics()[0];
  EXPECT_EQ(t.name, "src.out");
  EXPECT_EQ(t.index, static_cast<int>(ex.topics().size()));
  EXPECT_EQ(t.component, -1);
  std::vector<std::int64_t> stamps;
  ex.subscribe(t.index, [&stamps](const Topic&, const Slot& s) { stamps.push_back(s.stamp_ns); });
  ex.run({});
  EXPECT_EQ(stamps, (std::vector<std::int64_t>{0, 2 * kMs}));
}

/// Every sample of every topic as "stamp topic value", forgotten on a rewind.
struct Log final : Sink {
  std::vector<std::string> lines;
  int rewinds = 0;
  void on_sample(const Topic& t, const Slot& s) override {
    lines.push_back(std::to_string(s.stamp_ns) + " " + t.name + " " +
                    std::to_string(static_cast<const msgs::Scalar*>(s.data)->value));
  }
  void on_rewind() override {
    lines.clear();
    ++rewinds;
  }
};

TEST(External, ASeekBackStartsTheSourcesOverAndReachesWhatAPlainRunReaches) {
  const std::vector<std::int64_t> stamps = {0, kMs / 2, 2 * kMs, 3 * kMs};
  auto run = [&](std::function<GateAction(Executor&, double&)> gate) {
    Executor ex(probes_graph(), registry());
    ScriptedSource source(*ex.inlet("src.out"), stamps);
    ex.add_source(source);
    Log log;
    ex.subscribe(log, [](const Topic&) { return true; });
    ex.subscribe(ex.external_topics()[0].index, log);
    RunOptions o;
    if (gate) o.gate = [&](double& rate) { return gate(ex, rate); };
    ex.run(o);
    return std::make_pair(log.lines, log.rewinds);
  };
  const auto plain = run({});
  int calls = 0;
  const auto sought = run([&](Executor& ex, double&) {
    GateAction a;
    if (ex.now_ns() == 3 * kMs && calls++ == 0) a.seek_ns = kMs;  // at the last tick: back to 1 ms
    return a;
  });
  EXPECT_EQ(sought.second, 1);
  EXPECT_EQ(sought.first, plain.first);
}

TEST(External, ASeekBackNeedsSourcesThatRewind) {
  Executor ex(probes_graph(), registry());
  ScriptedSource source(*ex.inlet("src.out"), {0});
  source.rewindable = false;
  ex.add_source(source);
  RunOptions o;
  o.gate = [&](double&) {
    GateAction a;
    if (ex.now_ns() == 2 * kMs) a.seek_ns = 0;
    return a;
  };
  EXPECT_THROW(ex.run(o), std::logic_error);
}

TEST(External, AGraphWithExternalChannelsNeedsAProvider) {
  Diagnostics d;
  auto spec = load_graph_text(
      "external: [src.out]\ncomponents:\n  - {name: now, type: probe}\nconnections:\n"
      "  - {from: src.out, to: now.in}\n",
      "inline.yaml", registry(), {}, d);
  EXPECT_FALSE(spec);
  ASSERT_FALSE(d.items().empty());
  EXPECT_EQ(
      d.items()[0].str(),
      "inline.yaml:1:1: error: this graph reads external channels (src.out) and runs only where something "
      "provides them, such as a recording: cohort replay FILE --graph inline.yaml (check it with cohort "
      "check inline.yaml --recording FILE)");
}
