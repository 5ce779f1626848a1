// Basic signal components: small, exact building blocks for examples, tests and benchmarks of
// the framework itself. Each declares its ports, parameters and state like any component.
#pragma once

#include "components/msgs/scalar.h"
#include "framework/core/component.h"
#include "framework/core/context.h"

namespace cohort::basic {

/// Publishes a constant, or a step from `value` to `after` at time `at`.
class Constant : public Component {
 public:
  explicit Constant(Builder& b);
  void step(Context& ctx) const override;

 private:
  OutputPort<msgs::Scalar> out_;
  double value_, after_, at_;
};

/// out = k * in (direct feedthrough).
class Gain : public Component {
 public:
  explicit Gain(Builder& b);
  void step(Context& ctx) const override;

 private:
  InputPort<msgs::Scalar> in_;
  OutputPort<msgs::Scalar> out_;
  double k_;
};

/// out = sum of all connected inputs (fan-in, direct feedthrough).
class Sum : public Component {
 public:
  explicit Sum(Builder& b);
  void step(Context& ctx) const override;

 private:
  InputPort<msgs::Scalar> in_;
  OutputPort<msgs::Scalar> out_;
};

/// Forward-Euler integrator: publishes its state, then adds in * period (no direct feedthrough).
class Integrator : public Component {
 public:
  explicit Integrator(Builder& b);
  void step(Context& ctx) const override;

 private:
  InputPort<msgs::Scalar> in_;
  OutputPort<msgs::Scalar> out_;
  StateHandle<double> x_;
};

/// Gaussian noise from a generator seeded by the instance's seed.
class Noise : public Component {
 public:
  explicit Noise(Builder& b);
  void step(Context& ctx) const override;

 private:
  OutputPort<msgs::Scalar> out_;
  StateHandle<std::uint64_t> rng_;
  double mean_, sigma_;
};

/// Publishes the stamp [s] of the latest input sample it saw, to observe scheduling.
class StampProbe : public Component {
 public:
  explicit StampProbe(Builder& b);
  void step(Context& ctx) const override;

 private:
  InputPort<msgs::Scalar> in_;
  OutputPort<msgs::Scalar> stamp_;
  OutputPort<msgs::Scalar> value_;
};

}  // namespace cohort::basic
