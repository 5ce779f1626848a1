#include "framework/exec/executor.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "framework/core/schedule.h"

namespace cohort {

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
    std::vector<Tap> taps;
  };
  std::vector<Watched> watched;  // outputs somebody taps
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
    const double rate = c.rate_hz > 0 ? c.rate_hz : 1e9 / static_cast<double>(step_ns_);
    const double ticks = 1e9 / rate / static_cast<double>(step_ns_);
    n->period_ticks = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(ticks)));
    n->ctx->set_period_ns(static_cast<std::int64_t>(n->period_ticks) * step_ns_);
    nodes_.push_back(std::move(n));
  }
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const auto& outs = nodes_[i]->inst.schema.outputs;
    for (std::size_t p = 0; p < outs.size(); ++p)
      topics_.push_back({nodes_[i]->name + "." + outs[p].name, static_cast<int>(i), static_cast<int>(p),
                         outs[p].type, &nodes_[i]->ctx->output_slot(static_cast<int>(p))});
  }
  auto port_index = [](const std::vector<PortSpec>& ports, const std::string& n) {
    for (std::size_t i = 0; i < ports.size(); ++i)
      if (ports[i].name == n) return static_cast<int>(i);
    return -1;
  };
  std::vector<std::pair<int, int>> edges;
  for (const auto& c : spec_.connections) {
    const int a = find(c.from_component), b = find(c.to_component);
    if (a < 0 || b < 0) throw std::invalid_argument("connection names an unknown component");
    const int out = port_index(nodes_[a]->inst.schema.outputs, c.from_port);
    const int in = port_index(nodes_[b]->inst.schema.inputs, c.to_port);
    if (out < 0 || in < 0) throw std::invalid_argument("connection names an unknown port");
    if (nodes_[a]->inst.schema.outputs[out].type != nodes_[b]->inst.schema.inputs[in].type)
      throw std::invalid_argument("connection joins ports of different types");
    nodes_[b]->ctx->connect_input(in, &nodes_[a]->ctx->output_slot(out));
    edges.emplace_back(a, b);
  }
  std::vector<bool> ft;
  for (const auto& n : nodes_) ft.push_back(n->inst.schema.feedthrough);
  ScheduleResult r = schedule(ft, edges);
  if (!r.loop.empty()) throw std::invalid_argument("the graph has an algebraic loop");
  order_ = std::move(r.order);
}

Executor::~Executor() = default;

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

void Executor::on_publish(int topic, Tap tap) {
  const Topic& t = topics_.at(topic);
  Node& n = *nodes_[t.component];
  for (auto& w : n.watched)
    if (w.output == t.output) {
      w.taps.push_back(std::move(tap));
      return;
    }
  n.watched.push_back({t.output, topic, t.slot->seq, {std::move(tap)}});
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
    for (auto& tap : w.taps) tap(topics_[w.topic], s);
  }
}

void Executor::start_at(std::int64_t t_ns) {
  if (tick_ != 0) throw std::logic_error("Executor::start_at after the clock has started");
  if (t_ns <= 0) return;
  tick_ = static_cast<std::uint64_t>((t_ns + step_ns_ - 1) / step_ns_);
  for (auto& n : nodes_) n->next_tick = (tick_ + n->period_ticks - 1) / n->period_ticks * n->period_ticks;
}

void Executor::tick() {
  for (int i : order_) {
    Node& n = *nodes_[i];
    if (tick_ < n.next_tick) continue;
    step_node(n);
    n.next_tick = tick_ + n.period_ticks;
  }
  ++tick_;
}

RunResult Executor::run(const RunOptions& o) {
  using clock = std::chrono::steady_clock;
  const double duration = o.duration_s > 0 ? o.duration_s : spec_.clock.duration_s;
  // The last tick run is the one at `duration` (inclusive), unless the duration is 0 (forever).
  const std::uint64_t end_tick =
      duration > 0
          ? static_cast<std::uint64_t>(std::llround(duration * 1e9 / static_cast<double>(step_ns_))) + 1
          : UINT64_MAX;
  const bool wall = spec_.clock.mode == ClockMode::Wall;
  const bool paced = wall || o.realtime;
  RunResult r;
  const auto start = clock::now();
  const std::uint64_t first_tick = tick_;
  auto next_progress = start;
  const auto progress_step =
      std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(o.progress_period_s));
  while (tick_ < end_tick) {
    if (o.stop && o.stop->load(std::memory_order_relaxed)) {
      r.stopped = true;
      break;
    }
    if (paced) {
      const auto due =
          start + std::chrono::nanoseconds(static_cast<std::int64_t>(tick_ - first_tick) * step_ns_);
      const auto now = clock::now();
      if (now < due) {
        std::this_thread::sleep_until(due);
      } else if (wall) {
        // Wall clock: a tick that is already a step late is skipped, so time stays real.
        const auto behind = static_cast<std::uint64_t>((now - due).count() / step_ns_);
        if (behind > 0) {
          r.late_ticks += behind;
          tick_ += behind;
          if (tick_ >= end_tick) break;
        }
      }
    }
    tick();
    ++r.ticks;
    if (o.progress && (paced || (r.ticks & 63) == 0)) {  // reading the clock every tick costs
      const auto now = clock::now();
      if (now >= next_progress) {
        o.progress(static_cast<double>(now_ns()) * 1e-9, std::chrono::duration<double>(now - start).count());
        next_progress = now + progress_step;
      }
    }
  }
  r.sim_s = tick_ > 0 ? static_cast<double>((tick_ - 1) * static_cast<std::uint64_t>(step_ns_)) * 1e-9 : 0;
  r.wall_s = std::chrono::duration<double>(clock::now() - start).count();
  return r;
}

}  // namespace cohort
