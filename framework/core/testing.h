// Harness: drive one component alone, for unit tests. Fix inputs, step, read outputs.
//
//   Harness h = Harness::of<Gain>({{"k", 3.0}});
//   h.set("in", Scalar{2.0});
//   h.step(0.1);                        // one step at t = 0.1 s
//   EXPECT_EQ(h.out<Scalar>("out")->value, 6.0);
#pragma once

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "framework/core/context.h"
#include "framework/core/registry.h"

namespace cohort {

class Harness {
 public:
  /// Builds T with the given parameters; throws std::invalid_argument if a parameter is invalid,
  /// std::logic_error if T declares a name twice (require_unique_names).
  template <class T>
  static Harness of(const ParamValues& values = {}, std::uint64_t seed = 1) {
    return Harness(Registry::Factory([](Builder& b) { return std::make_unique<T>(b); }), "test", values,
                   seed);
  }
  Harness(const Registry::Factory& f, const std::string& type, const ParamValues& values, std::uint64_t seed);

  /// Sets the value an input reads (connection k of a fan-in input), stamped at the current time.
  template <class T>
  void set(const std::string& input, const T& v, std::size_t k = 0) {
    Slot& s = source(input, msg_type<T>(), k);
    *static_cast<T*>(s.data) = v;
    s.stamp_ns = t_ns_;
    ++s.seq;
  }
  /// Makes an input read "nothing published" again.
  void clear(const std::string& input, std::size_t k = 0);

  /// Steps once at time t [s] (default: one period after the last step).
  void step(double t);
  void step();
  /// Steps n times at the component's period.
  void run(int n) {
    for (int i = 0; i < n; ++i) step();
  }

  /// Latest value of an output, or nullptr if the component never wrote it.
  template <class T>
  const T* out(const std::string& output) const {
    const Slot& s = ctx_->output_slot(output_index(output, msg_type<T>()));
    return s.seq ? static_cast<const T*>(s.data) : nullptr;
  }
  /// Number of times the output was written so far.
  std::uint64_t writes(const std::string& output) const;

  Context& context() { return *ctx_; }
  const ComponentSchema& schema() const { return inst_.schema; }
  const Component& component() const { return *inst_.component; }
  /// Number of times the named warning was counted.
  std::uint64_t warnings(const std::string& what) const;

 private:
  Slot& source(const std::string& input, const MsgType* type, std::size_t k);
  int output_index(const std::string& output, const MsgType* type) const;
  Instance inst_;
  std::unique_ptr<Context> ctx_;
  std::vector<std::vector<std::unique_ptr<Slot>>> sources_;  // per input, per connection
  std::int64_t t_ns_ = 0;
  std::uint64_t steps_ = 0;
};

}  // namespace cohort
