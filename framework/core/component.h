// The component contract.
//
// A component declares, in its constructor and through a Builder, its typed input and output
// ports, its parameters, its state, its default rate and whether its outputs depend directly on
// the inputs of the same step. All of its work happens in step(), which reads the time, the
// inputs and the state from a Context and writes outputs to it. step() is const: everything that
// changes lives in the Context. A component does no I/O and reads no clock, which is what makes
// a simulated run repeatable and a recorded run re-executable.
//
//   class Gain : public Component {
//    public:
//     explicit Gain(Builder& b)
//         : in_(b.input<Scalar>("in", "signal")), out_(b.output<Scalar>("out", "scaled signal")),
//           k_(b.real("k").range(-10, 10).doc("gain").def(2.0)) { b.feedthrough(true); }
//     void step(Context& ctx) const override {
//       if (const Scalar* x = ctx.get(in_)) ctx.write(out_).value = k_ * x->value;
//     }
//    private:
//     InputPort<Scalar> in_; OutputPort<Scalar> out_; double k_;
//   };
//
// Names are unique per component type among its inputs, among its outputs and among its
// parameters; Registry::add rejects a type that declares one twice.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "framework/core/msg_type.h"
#include "framework/core/param_decl.h"
#include "framework/core/params.h"

namespace cohort {

class Context;

/// Handle to a declared input port (index into the component's inputs).
template <class T>
struct InputPort {
  int index = -1;
};
/// Handle to a declared output port.
template <class T>
struct OutputPort {
  int index = -1;
};
/// Handle to a declared piece of state.
template <class S>
struct StateHandle {
  int index = -1;
};

/// Whether an input must be connected, and whether it takes several connections.
enum class Need {
  Required,  ///< exactly one connection; the graph is rejected without it
  Optional,  ///< zero or one connection
  Many,      ///< zero or more connections (fan-in), read with Context::count/get(port, k)
};

struct PortSpec {
  std::string name;
  std::string doc;
  const MsgType* type = nullptr;
  Need need = Need::Required;
};

/// A type-erased box for one piece of component state.
struct StateBox {
  virtual ~StateBox() = default;
  virtual std::unique_ptr<StateBox> clone() const = 0;
};
template <class S>
struct TypedStateBox final : StateBox {
  S value;
  explicit TypedStateBox(S v) : value(std::move(v)) {}
  std::unique_ptr<StateBox> clone() const override { return std::make_unique<TypedStateBox<S>>(value); }
};

struct StateSpec {
  std::string name;
  std::string doc;
  std::shared_ptr<const StateBox> initial;  ///< cloned into each new Context
};

/// Everything a component declared: what `cohort components` prints and the loader checks.
struct ComponentSchema {
  std::string type;
  std::string doc;
  std::vector<PortSpec> inputs;
  std::vector<PortSpec> outputs;
  std::vector<ParamSpec> params;
  std::vector<StateSpec> states;
  double rate_hz = 0;       ///< default step rate [Hz]
  bool feedthrough = true;  ///< outputs depend on the same step's inputs

  const PortSpec* input(const std::string& n) const;
  const PortSpec* output(const std::string& n) const;
  const ParamSpec* param(const std::string& n) const;
};

/// Throws std::logic_error naming the type and the name when two inputs, two outputs or two
/// parameters of `s` share a name. An input and an output may share one: a connection names an
/// output after `from:` and an input after `to:`, and a relay names both after what it passes on.
void require_unique_names(const ComponentSchema& s);

/// A parameter problem a component found after reading its values (e.g. two lists of unequal
/// length); the loader reports it at the parameter's place in the graph file.
struct ParamProblem {
  std::string param;
  std::string message;
};

/// Collects a component's declarations and hands it its configured parameter values.
class Builder {
 public:
  /// values: what the graph set (validated); unset parameters take their defaults.
  explicit Builder(std::string type, ParamValues values = {});

  template <class T>
  InputPort<T> input(std::string name, std::string doc, Need need = Need::Required) {
    schema_.inputs.push_back({std::move(name), std::move(doc), msg_type<T>(), need});
    return InputPort<T>{static_cast<int>(schema_.inputs.size()) - 1};
  }
  template <class T>
  OutputPort<T> output(std::string name, std::string doc) {
    schema_.outputs.push_back({std::move(name), std::move(doc), msg_type<T>(), Need::Optional});
    return OutputPort<T>{static_cast<int>(schema_.outputs.size()) - 1};
  }
  template <class S>
  StateHandle<S> state(std::string name, S initial, std::string doc = "") {
    schema_.states.push_back(
        {std::move(name), std::move(doc), std::make_shared<TypedStateBox<S>>(std::move(initial))});
    return StateHandle<S>{static_cast<int>(schema_.states.size()) - 1};
  }

  // Parameters: each starts a declaration that names its unit, range, options and doc and ends
  // with def(value) or required(), which returns the configured value (framework/core/param_decl.h).
  RealParam real(std::string name) { return RealParam(schema_.params, values_, std::move(name)); }
  IntParam integer(std::string name) { return IntParam(schema_.params, values_, std::move(name)); }
  FlagParam flag(std::string name) { return FlagParam(schema_.params, values_, std::move(name)); }
  RealsParam reals(std::string name) { return RealsParam(schema_.params, values_, std::move(name)); }
  TableParam table(std::string name) { return TableParam(schema_.params, values_, std::move(name)); }
  /// One of named options, read as the component's value of type E.
  template <class E>
  ChoiceParam<E> choice(std::string name) {
    return ChoiceParam<E>(schema_.params, values_, std::move(name));
  }

  void doc(std::string d) { schema_.doc = std::move(d); }
  void rate(double hz) { schema_.rate_hz = hz; }
  void feedthrough(bool f) { schema_.feedthrough = f; }
  /// Reports a problem with a parameter's value that only the component can see.
  void problem(const std::string& param, const std::string& message) {
    problems_.push_back({param, message});
  }

  const ComponentSchema& schema() const { return schema_; }
  ComponentSchema take_schema() { return std::move(schema_); }
  const std::vector<ParamProblem>& problems() const { return problems_; }

 private:
  ComponentSchema schema_;
  ParamValues values_;
  std::vector<ParamProblem> problems_;
};

/// Base of every component: see the file comment.
class Component {
 public:
  virtual ~Component() = default;
  /// One step at ctx.time(): read inputs and state, write outputs and state.
  virtual void step(Context& ctx) const = 0;
};

}  // namespace cohort
