#include "framework/core/testing.h"

#include <cmath>

namespace cohort {

Harness::Harness(const Registry::Factory& f, const std::string& type, const ParamValues& values,
                 std::uint64_t seed) {
  Builder b(type, values);
  inst_.component = f(b);
  inst_.problems = b.problems();
  inst_.schema = b.take_schema();
  require_unique_names(inst_.schema);
  for (const auto& p : inst_.schema.params) {
    auto it = values.find(p.name);
    if (it != values.end()) {
      const std::string e = p.check(it->second);
      if (!e.empty()) throw std::invalid_argument(e);
    }
  }
  for (const auto& [name, v] : values)
    if (!inst_.schema.param(name)) throw std::invalid_argument("unknown parameter '" + name + "'");
  if (!inst_.problems.empty()) throw std::invalid_argument(inst_.problems.front().message);
  ctx_ = std::make_unique<Context>(inst_.schema, seed);
  const double rate = inst_.schema.rate_hz > 0 ? inst_.schema.rate_hz : 100.0;
  ctx_->set_period_ns(static_cast<std::int64_t>(std::llround(1e9 / rate)));
  sources_.resize(inst_.schema.inputs.size());
}

Slot& Harness::source(const std::string& input, const MsgType* type, std::size_t k) {
  for (std::size_t i = 0; i < inst_.schema.inputs.size(); ++i) {
    const auto& spec = inst_.schema.inputs[i];
    if (spec.name != input) continue;
    if (spec.type != type)
      throw std::invalid_argument("input '" + input + "' takes " + spec.type->name + ", not " + type->name);
    auto& conns = sources_[i];
    while (conns.size() <= k) {
      conns.push_back(type->make_slot(type));
      ctx_->connect_input(static_cast<int>(i), conns.back().get());
    }
    return *conns[k];
  }
  throw std::invalid_argument("no input named '" + input + "'");
}

void Harness::clear(const std::string& input, std::size_t k) {
  for (std::size_t i = 0; i < inst_.schema.inputs.size(); ++i)
    if (inst_.schema.inputs[i].name == input && k < sources_[i].size()) sources_[i][k]->seq = 0;
}

int Harness::output_index(const std::string& output, const MsgType* type) const {
  for (std::size_t i = 0; i < inst_.schema.outputs.size(); ++i) {
    const auto& spec = inst_.schema.outputs[i];
    if (spec.name != output) continue;
    if (spec.type != type)
      throw std::invalid_argument("output '" + output + "' carries " + spec.type->name + ", not " +
                                  type->name);
    return static_cast<int>(i);
  }
  throw std::invalid_argument("no output named '" + output + "'");
}

std::uint64_t Harness::writes(const std::string& output) const {
  for (std::size_t i = 0; i < inst_.schema.outputs.size(); ++i)
    if (inst_.schema.outputs[i].name == output) return ctx_->output_slot(static_cast<int>(i)).seq;
  throw std::invalid_argument("no output named '" + output + "'");
}

void Harness::step(double t) {
  t_ns_ = static_cast<std::int64_t>(std::llround(t * 1e9));
  ctx_->set_time(t_ns_, steps_++);
  inst_.component->step(*ctx_);
}

void Harness::step() {
  if (steps_ == 0) {
    step(0.0);
    return;
  }
  t_ns_ += ctx_->period_ns();
  ctx_->set_time(t_ns_, steps_++);
  inst_.component->step(*ctx_);
}

std::uint64_t Harness::warnings(const std::string& what) const {
  for (const auto& w : ctx_->warnings())
    if (what == w.what) return w.count;
  return 0;
}

}  // namespace cohort
