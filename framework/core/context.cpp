#include "framework/core/context.h"

namespace cohort {

Context::Context(const ComponentSchema& schema, std::uint64_t seed) : schema_(&schema), seed_(seed) {
  inputs_.resize(schema.inputs.size());
  outputs_.reserve(schema.outputs.size());
  for (const auto& o : schema.outputs) outputs_.push_back(o.type->make_slot(o.type));
  reset_state();
}

void Context::reset_state() {
  states_.clear();
  states_.reserve(schema_->states.size());
  for (const auto& s : schema_->states) states_.push_back(s.initial->clone());
}

void Context::reset() {
  reset_state();
  for (auto& slot : outputs_) reset_slot(*slot);
  warnings_.clear();
  time_ns_ = 0;
  step_index_ = 0;
}

void Context::connect_input(int i, const Slot* source) {
  auto& b = inputs_[i];
  b.sources.push_back(source);
  b.first = b.sources.front();
}

void Context::warn(const char* what) {
  for (auto& w : warnings_) {
    if (w.what == what || std::strcmp(w.what, what) == 0) {
      ++w.count;
      return;
    }
  }
  warnings_.push_back({what, 1, time_ns_});
}

std::uint64_t derive_seed(std::uint64_t graph_seed, const std::string& instance_name) {
  // FNV-1a over the name, mixed with the seed through splitmix64: stable across platforms.
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : instance_name) {
    h ^= c;
    h *= 1099511628211ull;
  }
  std::uint64_t z = graph_seed + 0x9e3779b97f4a7c15ull * (h | 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

}  // namespace cohort
