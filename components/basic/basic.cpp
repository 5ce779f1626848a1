#include "components/basic/basic.h"

#include <cmath>

#include "framework/core/registry.h"

namespace cohort {
namespace basic {

namespace {

/// splitmix64: a tiny, well-mixed generator whose whole state is one integer.
std::uint64_t next(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}
double uniform(std::uint64_t& s) {
  return static_cast<double>(next(s) >> 11) * 0x1.0p-53;
}
}  // namespace

Constant::Constant(Builder& b)
    : out_(b.output<msgs::Scalar>("out", "the constant")),
      value_(b.real("value").range(-1e12, 1e12).doc("value published").def(1.0)),
      after_(
          b.real("after").range(-1e12, 1e12).doc("value published from time `at` on (when at > 0)").def(0.0)),
      at_(b.real("at").unit("s").range(0, 1e9).doc("time of the step to `after`; 0 = never").def(0.0)) {
  b.doc("Publishes a constant (optionally stepping to another value at a given time)");
  b.feedthrough(false);
}
void Constant::step(Context& ctx) const {
  ctx.write(out_).value = (at_ > 0 && ctx.time() >= at_) ? after_ : value_;
}

Gain::Gain(Builder& b)
    : in_(b.input<msgs::Scalar>("in", "signal")),
      out_(b.output<msgs::Scalar>("out", "k * in")),
      k_(b.real("k").range(-1e9, 1e9).doc("gain").def(1.0)) {
  b.doc("Multiplies its input by k");
}
void Gain::step(Context& ctx) const {
  if (const msgs::Scalar* x = ctx.get(in_)) ctx.write(out_).value = k_ * x->value;
}

Sum::Sum(Builder& b)
    : in_(b.input<msgs::Scalar>("in", "signals to add", Need::Many)),
      out_(b.output<msgs::Scalar>("out", "their sum")) {
  b.doc("Adds every connected input");
}
void Sum::step(Context& ctx) const {
  double s = 0;
  for (std::size_t k = 0; k < ctx.count(in_); ++k)
    if (const msgs::Scalar* x = ctx.get(in_, k)) s += x->value;
  ctx.write(out_).value = s;
}

Integrator::Integrator(Builder& b)
    : in_(b.input<msgs::Scalar>("in", "rate of change [1/s]", Need::Optional)),
      out_(b.output<msgs::Scalar>("out", "integral")),
      x_(b.state<double>("x", b.real("initial").range(-1e12, 1e12).doc("initial value").def(0.0),
                         "integral so far")) {
  b.doc("Integrates its input with forward Euler at its own period");
  b.feedthrough(false);
}
void Integrator::step(Context& ctx) const {
  double& x = ctx.state(x_);
  ctx.write(out_).value = x;
  if (const msgs::Scalar* u = ctx.get(in_)) x += u->value * ctx.period();
}

Noise::Noise(Builder& b)
    : out_(b.output<msgs::Scalar>("out", "a Gaussian sample per step")),
      rng_(b.state<std::uint64_t>("rng", 0, "generator state (0: not yet seeded)")),
      mean_(b.real("mean").range(-1e12, 1e12).doc("mean").def(0.0)),
      sigma_(b.real("sigma").range(0, 1e12).doc("standard deviation").def(1.0)) {
  b.doc("Gaussian noise, seeded from the graph seed and the instance name");
  b.feedthrough(false);
}
void Noise::step(Context& ctx) const {
  std::uint64_t& s = ctx.state(rng_);
  if (s == 0) s = ctx.seed() | 1;
  // Box-Muller from two uniforms in (0, 1].
  const double u1 = 1.0 - uniform(s), u2 = uniform(s);
  ctx.write(out_).value = mean_ + sigma_ * std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * M_PI * u2);
}

StampProbe::StampProbe(Builder& b)
    : in_(b.input<msgs::Scalar>("in", "signal to watch")),
      stamp_(b.output<msgs::Scalar>("stamp", "publish time of the latest input sample [s]; -1 if none")),
      value_(b.output<msgs::Scalar>("value", "the latest input value")) {
  b.doc("Reports the stamp of the input sample it reads (for scheduling tests)");
}
void StampProbe::step(Context& ctx) const {
  const Sample<msgs::Scalar> s = ctx.sample(in_);
  ctx.write(stamp_).value = s ? static_cast<double>(s.stamp_ns) * 1e-9 : -1.0;
  ctx.write(value_).value = s ? s.value->value : std::nan("");
}

}  // namespace basic

void register_basic(Registry& r) {
  r.add<basic::Constant>("constant", "Publishes a constant");
  r.add<basic::Gain>("gain", "Multiplies its input by k");
  r.add<basic::Sum>("sum", "Adds every connected input");
  r.add<basic::Integrator>("integrator", "Integrates its input");
  r.add<basic::Noise>("noise", "Seeded Gaussian noise");
  r.add<basic::StampProbe>("stamp_probe", "Reports the stamp of the input sample it reads");
}

}  // namespace cohort
