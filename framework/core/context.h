// Context: all that changes about one component instance, and its only window on the world.
//
// It owns the component's output slots and state, points at the output slots its inputs are
// connected to, and carries the time of the current step. The executor (framework/exec) and the
// test Harness (framework/core/testing.h) are the two things that drive it.
#pragma once

#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "framework/core/component.h"

namespace cohort {

/// A sample read from an input: the value and when its producer published it.
template <class T>
struct Sample {
  const T* value = nullptr;   ///< nullptr when nothing was ever published there
  std::int64_t stamp_ns = 0;  ///< publish time [ns]
  std::uint64_t seq = 0;      ///< producer's publish count
  explicit operator bool() const { return value != nullptr; }
};

/// A warning a component counted instead of printing (components do no I/O).
struct WarningCount {
  const char* what = nullptr;  ///< a string literal naming the condition
  std::uint64_t count = 0;
  std::int64_t first_ns = 0;  ///< when it first happened [ns]
};

class Context {
 public:
  /// Builds a context for one instance of a component with the given schema.
  Context(const ComponentSchema& schema, std::uint64_t seed);
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  // --- time --------------------------------------------------------------------------------
  /// Time of this step [s].
  double time() const { return static_cast<double>(time_ns_) * 1e-9; }
  /// Time of this step [ns].
  std::int64_t time_ns() const { return time_ns_; }
  /// This component's step period [s].
  double period() const { return static_cast<double>(period_ns_) * 1e-9; }
  std::int64_t period_ns() const { return period_ns_; }
  /// Number of this step, counting from 0 at the first step.
  std::uint64_t step_index() const { return step_index_; }
  /// Seed of this instance: derived from the graph seed and the instance name.
  std::uint64_t seed() const { return seed_; }

  // --- inputs ------------------------------------------------------------------------------
  /// Latest value on the input (first connection), or nullptr if none was ever published.
  template <class T>
  const T* get(InputPort<T> p) const {
    const Slot* s = inputs_[p.index].first;
    return (s && s->seq) ? static_cast<const T*>(s->data) : nullptr;
  }
  /// Latest sample with its stamp.
  template <class T>
  Sample<T> sample(InputPort<T> p, std::size_t k = 0) const {
    const auto& src = inputs_[p.index].sources;
    if (k >= src.size() || !src[k]->seq) return {};
    return {static_cast<const T*>(src[k]->data), src[k]->stamp_ns, src[k]->seq};
  }
  /// Number of connections into the input (fan-in ports have any number).
  template <class T>
  std::size_t count(InputPort<T> p) const {
    return inputs_[p.index].sources.size();
  }
  /// Latest value on the k-th connection of a fan-in input, or nullptr.
  template <class T>
  const T* get(InputPort<T> p, std::size_t k) const {
    const auto& src = inputs_[p.index].sources;
    return (k < src.size() && src[k]->seq) ? static_cast<const T*>(src[k]->data) : nullptr;
  }

  // --- outputs -----------------------------------------------------------------------------
  /// Publishes on the output at this step's time and returns the value to fill in place.
  /// The previous value is kept, so a component may update only what changed.
  template <class T>
  T& write(OutputPort<T> p) {
    Slot* s = outputs_[p.index].get();
    s->stamp_ns = time_ns_;
    ++s->seq;
    return *static_cast<T*>(s->data);
  }
  template <class T>
  void publish(OutputPort<T> p, const T& v) {
    write(p) = v;
  }

  // --- state -------------------------------------------------------------------------------
  template <class S>
  S& state(StateHandle<S> h) {
    return static_cast<TypedStateBox<S>*>(states_[h.index].get())->value;
  }
  template <class S>
  const S& state(StateHandle<S> h) const {
    return static_cast<const TypedStateBox<S>*>(states_[h.index].get())->value;
  }

  // --- diagnostics -------------------------------------------------------------------------
  /// Counts a warning; `what` must be a string literal (it is compared by address first).
  void warn(const char* what);
  const std::vector<WarningCount>& warnings() const { return warnings_; }

  // --- used by whoever drives the component ------------------------------------------------
  void set_time(std::int64_t t_ns, std::uint64_t step_index) {
    time_ns_ = t_ns;
    step_index_ = step_index;
  }
  void set_period_ns(std::int64_t p) { period_ns_ = p; }
  /// Adds a connection into input i.
  void connect_input(int i, const Slot* source);
  Slot& output_slot(int i) { return *outputs_[i]; }
  const Slot& output_slot(int i) const { return *outputs_[i]; }
  std::size_t num_outputs() const { return outputs_.size(); }
  std::size_t num_inputs() const { return inputs_.size(); }
  const std::vector<const Slot*>& input_sources(int i) const { return inputs_[i].sources; }
  /// Puts state back to what the component declared.
  void reset_state();
  /// Puts everything back to what a new context holds: state, outputs (never published, in place:
  /// the inputs connected to them keep pointing at them), warnings and time.
  void reset();

 private:
  struct InputBinding {
    const Slot* first = nullptr;
    std::vector<const Slot*> sources;
  };
  const ComponentSchema* schema_;
  std::int64_t time_ns_ = 0;
  std::int64_t period_ns_ = 0;
  std::uint64_t step_index_ = 0;
  std::uint64_t seed_ = 0;
  std::vector<InputBinding> inputs_;
  std::vector<std::unique_ptr<Slot>> outputs_;
  std::vector<std::unique_ptr<StateBox>> states_;
  std::vector<WarningCount> warnings_;
};

/// Seed of an instance: a hash of the graph seed and its name, so that adding a component does
/// not change the random streams of the others.
std::uint64_t derive_seed(std::uint64_t graph_seed, const std::string& instance_name);

}  // namespace cohort
