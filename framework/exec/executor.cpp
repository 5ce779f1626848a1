#include "framework/exec/executor.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "framework/exec/pacer.h"
#include "framework/exec/tick_order.h"

namespace cohort {

namespace {

int port_index(const std::vector<PortSpec>& ports, const std::string& n) {
  for (std::size_t i = 0; i < ports.size(); ++i)
    if (ports[i].name == n) return static_cast<int>(i);
  return -1;
}

/// A sink made of a function (Executor::subscribe(int, function)).
class FunctionSink final : public Sink {
 public:
  explicit FunctionSink(std::function<void(const Topic&, const Slot&)> f) : f_(std::move(f)) {}
  void on_sample(const Topic& t, const Slot& s) override { f_(t, s); }

 private:
  std::function<void(const Topic&, const Slot&)> f_;
};

void copy_sample(const Slot& from, Slot& to) {
  from.type->copy(from.data, to.data);
  to.stamp_ns = from.stamp_ns;
  ++to.seq;
}

}  // namespace

/// The producer of a graph's external channels with one component name: it steps every tick at
/// its place in the order and publishes what its sources staged since its last step.
struct Executor::External {
  std::string name;
  bool feedthrough = true;
  std::size_t position = 0;  // without feedthrough: steps before the component at this index
  struct Channel {
    std::string port;
    Inlet inlet;
    std::unique_ptr<Slot> staged;  // filled by a source
    std::unique_ptr<Slot> out;     // what consumers read
    std::uint64_t published = 0;   // staged->seq last published
    const Topic* topic = nullptr;  // in external_topics_
    std::vector<Sink*> sinks;      // subscribed to it
  };
  std::vector<std::unique_ptr<Channel>> channels;

  Channel* channel(const std::string& port) {
    for (auto& c : channels)
      if (c->port == port) return c.get();
    return nullptr;
  }
  /// At the start of a tick: what was staged with a stamp before it belongs to an earlier time,
  /// so every consumer of this tick reads it.
  void publish_earlier(std::int64_t now_ns) {
    for (auto& c : channels)
      if (c->staged->seq != c->published && c->staged->stamp_ns < now_ns) publish(*c);
  }
  /// At its place in the tick: the rest (stamped at the tick).
  void step() {
    for (auto& c : channels)
      if (c->staged->seq != c->published) publish(*c);
  }
  static void publish(Channel& c) {
    c.published = c.staged->seq;
    copy_sample(*c.staged, *c.out);
    for (Sink* sink : c.sinks) sink->on_sample(*c.topic, *c.out);
  }
  /// Back to nothing staged or published.
  void reset() {
    for (auto& c : channels) {
      reset_slot(*c->staged);
      reset_slot(*c->out);
      c->published = 0;
    }
  }
  /// Asks the source of an on-demand channel for what a consumer must read, and publishes it.
  static void settle(Channel& c, std::int64_t now_ns, bool this_tick) {
    c.inlet.on_demand->settle(c.inlet, now_ns, this_tick);
    if (c.staged->seq != c.published) publish(c);
  }
};

struct Executor::Node {
  std::string name;
  Instance inst;
  std::unique_ptr<Context> ctx;
  std::uint64_t period_ticks = 1;
  std::uint64_t next_tick = 0;
  InstanceStats stats;
  struct Watched {
    int output;
    int topic;
    std::uint64_t last_seq = 0;
    std::vector<Sink*> sinks;
  };
  std::vector<Watched> watched;  // outputs some sink subscribed to
  /// External channels it reads that a source may provide on demand (Source::settle).
  struct Demand {
    External::Channel* channel;
    bool this_tick;  // the channel's producer steps before this node within a tick
  };
  std::vector<Demand> demands;
};

Executor::Executor(const GraphSpec& spec, const Registry& registry)
    : spec_(spec), step_ns_(spec.clock.step_ns) {
  if (step_ns_ <= 0) throw std::invalid_argument("clock step must be positive");
  for (const auto& c : spec_.components) {
    if (!registry.has(c.type)) throw std::invalid_argument("unknown component type '" + c.type + "'");
    auto n = std::make_unique<Node>();
    n->name = c.name;
    n->inst = registry.make(c.type, c.params);
    n->ctx = std::make_unique<Context>(n->inst.schema, derive_seed(spec_.clock.seed, c.name));
    n->period_ticks = period_ticks(c.rate_hz, step_ns_);
    n->ctx->set_period_ns(static_cast<std::int64_t>(n->period_ticks) * step_ns_);
    nodes_.push_back(std::move(n));
  }
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const auto& outs = nodes_[i]->inst.schema.outputs;
    for (std::size_t p = 0; p < outs.size(); ++p)
      topics_.push_back({nodes_[i]->name + "." + outs[p].name, static_cast<int>(topics_.size()),
                         static_cast<int>(i), static_cast<int>(p), outs[p].type,
                         &nodes_[i]->ctx->output_slot(static_cast<int>(p))});
  }
  build_externals();
  for (const ExternalSpec& x : spec_.external)
    for (auto& e : externals_)
      for (auto& c : e->channels)
        if (c->inlet.topic == x.topic)
          external_topics_.push_back({x.topic, static_cast<int>(topics_.size() + external_topics_.size()), -1,
                                      -1, x.type, c->out.get()});
  for (const Topic& t : external_topics_)
    for (auto& e : externals_)
      for (auto& c : e->channels)
        if (c->inlet.topic == t.name) c->topic = &t;
  // A connection in `connections` may also start at an external channel: a process of a split
  // graph keeps every connection in the whole graph's order, which a fan-in input depends on.
  for (const auto& c : spec_.connections) wire(c, producer_slot(c), find(c.to_component));
  for (const auto& c : spec_.external_connections) {
    External* e = external(c.from_component);
    External::Channel* ch = e ? e->channel(c.from_port) : nullptr;
    if (!ch) throw std::invalid_argument("connection names an unknown external channel");
    wire(c, *ch->out, find(c.to_component));
  }
  compute_order();
  collect_demands();
}

Executor::External* Executor::external(const std::string& producer) const {
  for (auto& e : externals_)
    if (e->name == producer) return e.get();
  return nullptr;
}

Slot& Executor::producer_slot(const ConnectionSpec& c) {
  const int a = find(c.from_component);
  if (a < 0) {
    External* e = external(c.from_component);
    if (External::Channel* ch = e ? e->channel(c.from_port) : nullptr) return *ch->out;
    throw std::invalid_argument("connection names an unknown component '" + c.from_component + "'");
  }
  const int out = port_index(nodes_[a]->inst.schema.outputs, c.from_port);
  if (out < 0)
    throw std::invalid_argument("connection names an unknown port " + c.from_component + "." + c.from_port);
  return nodes_[a]->ctx->output_slot(out);
}

void Executor::collect_demands() {
  std::map<const External*, std::size_t> place;
  std::map<const Node*, std::size_t> node_place;
  for (std::size_t i = 0; i < order_.size(); ++i) {
    if (order_[i].ext) place[order_[i].ext] = i;
    if (order_[i].node) node_place[order_[i].node] = i;
  }
  auto add = [&](const ConnectionSpec& c) {
    External* e = external(c.from_component);
    External::Channel* ch = e ? e->channel(c.from_port) : nullptr;
    if (!ch) return;
    Node& consumer = *nodes_[find(c.to_component)];
    for (const Node::Demand& d : consumer.demands)
      if (d.channel == ch) return;
    consumer.demands.push_back({ch, place.at(e) < node_place.at(&consumer)});
  };
  for (const auto& c : spec_.connections) add(c);
  for (const auto& c : spec_.external_connections) add(c);
}

Executor::~Executor() = default;

void Executor::build_externals() {
  std::map<std::string, External*> by_name;
  for (const ExternalSpec& x : spec_.external) {
    if (!x.type) throw std::invalid_argument("external channel '" + x.topic + "' has no message type");
    const auto dot = x.topic.find('.');
    const std::string producer = x.topic.substr(0, dot);
    External*& e = by_name[producer];
    if (!e) {
      externals_.push_back(std::make_unique<External>());
      e = externals_.back().get();
      e->name = producer;
      e->feedthrough = x.feedthrough;
      e->position = x.position;
    } else if (e->feedthrough != x.feedthrough || e->position != x.position) {
      throw std::invalid_argument("external channels of '" + producer +
                                  "' are placed differently in the tick");
    }
    auto c = std::make_unique<External::Channel>();
    c->port = x.topic.substr(dot + 1);
    c->staged = x.type->make_slot(x.type);
    c->out = x.type->make_slot(x.type);
    c->inlet = Inlet{x.topic, c->staged.get()};
    e->channels.push_back(std::move(c));
  }
}

void Executor::wire(const ConnectionSpec& c, Slot& from, int to) {
  if (to < 0) throw std::invalid_argument("connection names an unknown component '" + c.to_component + "'");
  const int in = port_index(nodes_[to]->inst.schema.inputs, c.to_port);
  if (in < 0)
    throw std::invalid_argument("connection names an unknown port " + c.to_component + "." + c.to_port);
  if (from.type != nodes_[to]->inst.schema.inputs[in].type)
    throw std::invalid_argument("connection joins ports of different types");
  nodes_[to]->ctx->connect_input(in, &from);
}

void Executor::compute_order() {
  const auto names = tick_order(spec_, [this](const std::string& name) {
    const int i = find(name);
    if (i >= 0) return nodes_[i]->inst.schema.feedthrough;
    const External* e = external(name);
    if (!e) throw std::invalid_argument("the step order names '" + name + "', which the graph does not have");
    return e->feedthrough;
  });
  order_.clear();
  for (const std::string& name : names) {
    const int i = find(name);
    order_.push_back(i >= 0 ? Step{nodes_[i].get(), nullptr} : Step{nullptr, external(name)});
  }
}

const std::string& Executor::name(std::size_t i) const {
  return nodes_.at(i)->name;
}
const ComponentSchema& Executor::schema(std::size_t i) const {
  return nodes_.at(i)->inst.schema;
}
Context& Executor::context(std::size_t i) {
  return *nodes_.at(i)->ctx;
}
const Context& Executor::context(std::size_t i) const {
  return *nodes_.at(i)->ctx;
}
const InstanceStats& Executor::stats(std::size_t i) const {
  return nodes_.at(i)->stats;
}
std::int64_t Executor::period_ns(std::size_t i) const {
  return nodes_.at(i)->ctx->period_ns();
}

std::vector<int> Executor::order() const {
  std::vector<int> o;
  for (const Step& st : order_)
    if (st.node) o.push_back(find(st.node->name));
  return o;
}

int Executor::find(const std::string& name) const {
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (nodes_[i]->name == name) return static_cast<int>(i);
  return -1;
}

int Executor::find_topic(const std::string& name) const {
  for (std::size_t i = 0; i < topics_.size(); ++i)
    if (topics_[i].name == name) return static_cast<int>(i);
  return -1;
}

void Executor::remember(Sink& sink) {
  for (Sink* s : sinks_)
    if (s == &sink) return;
  sinks_.push_back(&sink);
}

void Executor::subscribe(int topic, Sink& sink) {
  const auto k = static_cast<std::size_t>(topic);
  if (topic >= 0 && k >= topics_.size()) {
    const Topic& t = external_topics_.at(k - topics_.size());
    sink.on_subscribe(t);
    remember(sink);
    for (auto& e : externals_)
      for (auto& c : e->channels)
        if (c->topic == &t) c->sinks.push_back(&sink);
    return;
  }
  const Topic& t = topics_.at(k);
  sink.on_subscribe(t);
  remember(sink);
  Node& n = *nodes_[t.component];
  for (auto& w : n.watched)
    if (w.output == t.output) {
      w.sinks.push_back(&sink);
      return;
    }
  n.watched.push_back({t.output, topic, t.slot->seq, {&sink}});
}

std::size_t Executor::subscribe(Sink& sink, const std::function<bool(const Topic&)>& wants) {
  std::size_t count = 0;
  for (const Topic& t : topics_)
    if (wants(t)) {
      subscribe(t.index, sink);
      ++count;
    }
  return count;
}

void Executor::subscribe(int topic, std::function<void(const Topic&, const Slot&)> on_sample) {
  owned_sinks_.push_back(std::make_unique<FunctionSink>(std::move(on_sample)));
  subscribe(topic, *owned_sinks_.back());
}

Inlet* Executor::inlet(const std::string& topic) {
  for (auto& e : externals_)
    for (auto& c : e->channels)
      if (c->inlet.topic == topic) return &c->inlet;
  return nullptr;
}

std::vector<Inlet*> Executor::inlets() {
  std::vector<Inlet*> all;
  for (const ExternalSpec& x : spec_.external) all.push_back(inlet(x.topic));
  return all;
}

void Executor::step_node(Node& n) {
  n.ctx->set_time(now_ns(), n.stats.steps);
  try {
    if (profiling_) {
      const auto t0 = std::chrono::steady_clock::now();
      n.inst.component->step(*n.ctx);
      n.stats.step_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    } else {
      n.inst.component->step(*n.ctx);
    }
  } catch (const std::exception& e) {
    char when[32];
    std::snprintf(when, sizeof when, "%.6f", static_cast<double>(now_ns()) * 1e-9);
    throw std::runtime_error("component '" + n.name + "' failed at t = " + when + " s: " + e.what());
  }
  ++n.stats.steps;
  for (auto& w : n.watched) {
    const Slot& s = n.ctx->output_slot(w.output);
    if (s.seq == w.last_seq) continue;
    w.last_seq = s.seq;
    for (Sink* sink : w.sinks) sink->on_sample(topics_[w.topic], s);
  }
}

void Executor::start_at(std::int64_t t_ns) {
  if (tick_ != 0) throw std::logic_error("Executor::start_at after the clock has started");
  if (t_ns <= 0) return;
  start_ns_ = t_ns;
  start_tick_ = static_cast<std::uint64_t>((t_ns + step_ns_ - 1) / step_ns_);
  place_clock(start_tick_);
}

void Executor::place_clock(std::uint64_t tick) {
  tick_ = tick;
  for (auto& n : nodes_) n->next_tick = (tick_ + n->period_ticks - 1) / n->period_ticks * n->period_ticks;
}

void Executor::rewind() {
  for (auto& n : nodes_) {
    n->ctx->reset();
    n->stats = {};
    for (auto& w : n->watched) w.last_seq = 0;
  }
  for (auto& e : externals_) e->reset();
  for (Source* s : sources_)
    if (!s->rewind(start_ns_))
      throw std::logic_error("a source of this run cannot rewind, so the run cannot seek backwards");
  for (Sink* s : sinks_) s->on_rewind();
  place_clock(start_tick_);
}

std::uint64_t Executor::seek_to(std::int64_t t_ns, std::uint64_t last, const std::atomic<bool>* stop) {
  // The ticks to have run: every one at or before t_ns, within the run.
  const std::uint64_t target =
      t_ns < 0 ? 0 : std::min<std::uint64_t>(static_cast<std::uint64_t>(t_ns / step_ns_) + 1, last);
  if (target < tick_) rewind();
  std::uint64_t ran = 0;
  for (; tick_ < target; ++ran) {
    if (stop && stop->load(std::memory_order_relaxed)) break;
    try {
      tick();
    } catch (const RunStopped&) {
      break;
    }
  }
  return ran;
}

void Executor::tick() {
  for (Source* s : sources_) s->advance_to(now_ns());
  for (auto& e : externals_) e->publish_earlier(now_ns());
  for (const Step& st : order_) {
    if (Node* node = st.node) {
      if (tick_ < node->next_tick) continue;
      for (const Node::Demand& d : node->demands)
        if (d.channel->inlet.on_demand) External::settle(*d.channel, now_ns(), d.this_tick);
      step_node(*node);
      node->next_tick = tick_ + node->period_ticks;
    } else {
      st.ext->step();
    }
  }
  ++tick_;
}

std::uint64_t Executor::end_tick(const RunOptions& o) const {
  if (o.end_ns) return *o.end_ns < 0 ? 0 : static_cast<std::uint64_t>(*o.end_ns / step_ns_) + 1;
  const double duration = spec_.clock.duration_s;
  // The last tick run is the one at `duration` (inclusive), unless the duration is 0 (forever).
  if (duration <= 0) return UINT64_MAX;
  return static_cast<std::uint64_t>(std::llround(duration * 1e9 / static_cast<double>(step_ns_))) + 1;
}

RunResult Executor::run(const RunOptions& o) {
  using clock = std::chrono::steady_clock;
  const std::uint64_t last = end_tick(o);
  const bool wall = spec_.clock.mode == ClockMode::Wall;
  double rate = wall ? 1.0 : o.rate;
  const double step_s = static_cast<double>(step_ns_) * 1e-9;
  RunResult r;
  r.start_s = static_cast<double>(now_ns()) * 1e-9;
  const Pacer whole(1.0);  // wall time of the run
  Pacer pacer(rate > 0 ? rate : 1.0);
  std::uint64_t first_tick = tick_;
  auto next_progress = whole.start();
  const auto progress_step =
      std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(o.progress_period_s));
  while (tick_ < last) {
    if (o.stop && o.stop->load(std::memory_order_relaxed)) {
      r.stopped = true;
      break;
    }
    if (o.gate) {
      const bool repace = consult_gate(o.gate, rate, wall, o.stop,
                                       [&](std::int64_t t_ns) { r.ticks += seek_to(t_ns, last, o.stop); });
      if (repace) {  // the pacer counts from its start at its rate
        pacer = Pacer(rate > 0 ? rate : 1.0);
        first_tick = tick_;
      }
      if (o.stop && o.stop->load(std::memory_order_relaxed)) {
        r.stopped = true;
        break;
      }
      if (tick_ >= last) break;  // a seek reached the end
    }
    if (rate > 0) {
      const double late_s = pacer.wait(static_cast<double>(tick_ - first_tick) * step_s);
      // Wall clock: a tick that is already a step late is skipped, so time stays real.
      const auto behind = wall ? static_cast<std::uint64_t>(late_s / step_s) : 0;
      if (behind > 0) {
        r.late_ticks += behind;
        tick_ += behind;
        if (tick_ >= last) break;
      }
    }
    try {
      tick();
    } catch (const RunStopped&) {  // a source's wait was ended by the stop: this tick is not done
      r.stopped = true;
      break;
    }
    ++r.ticks;
    if (o.progress && (rate > 0 || (r.ticks & 63) == 0)) {  // reading the clock every tick costs
      const auto now = clock::now();
      if (now >= next_progress) {
        o.progress(static_cast<double>(now_ns()) * 1e-9, whole.elapsed_s());
        next_progress = now + progress_step;
      }
    }
  }
  r.sim_s = tick_ > 0 ? static_cast<double>((tick_ - 1) * static_cast<std::uint64_t>(step_ns_)) * 1e-9 : 0;
  if (r.ticks == 0) r.sim_s = r.start_s;
  r.wall_s = whole.elapsed_s();
  return r;
}

}  // namespace cohort
