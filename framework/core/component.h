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
//           k_(b.real("k", 2.0, "", -10, 10, "gain")) { b.feedthrough(true); }
//     void step(Context& ctx) const override {
//       if (const Scalar* x = ctx.get(in_)) ctx.write(out_).value = k_ * x->value;
//     }
//    private:
//     InputPort<Scalar> in_; OutputPort<Scalar> out_; double k_;
//   };
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "framework/core/msg_type.h"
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

  // Parameters: each returns the configured value (or the default). A std::nullopt default
  // makes the parameter required; while only the schema is read, a required parameter returns
  // the nearest allowed value to zero.
  double real(const std::string& name, std::optional<double> def, const std::string& unit, double min,
              double max, const std::string& doc);
  std::int64_t integer(const std::string& name, std::optional<std::int64_t> def, std::int64_t min,
                       std::int64_t max, const std::string& doc);
  bool flag(const std::string& name, bool def, const std::string& doc);
  std::string text(const std::string& name, std::optional<std::string> def, std::vector<std::string> choices,
                   const std::string& doc);
  std::vector<double> reals(const std::string& name, std::optional<std::vector<double>> def,
                            const std::string& unit, double min, double max, const std::string& doc);
  Table table(const std::string& name, std::optional<Table> def, int row_size, const std::string& unit,
              double min, double max, const std::string& doc);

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
  const ParamValue* find(const std::string& name) const;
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
