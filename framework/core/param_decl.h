// Declaring a component parameter. Builder::real(name) and its kin start a declaration; every
// property is named where it is given (unit, range, columns, options, doc), and the declaration
// ends with def(value), whose type must fit the kind, or with required() for a parameter the graph
// must set. The end adds the parameter to the component's schema and returns the value the graph
// gave, else the default.
//
//   k_ = b.real("k").unit("m").range(0, 100).doc("gain").def(1.0);
//   id_ = b.integer("id").range(1, 1000).doc("own robot id").required();
//   facing_ = b.choice<Facing>("facing")
//                 .option("predicted", Facing::Predicted)
//                 .option("current", Facing::Current)
//                 .doc("heading in (18c)")
//                 .def(Facing::Predicted);
//
// The declaration types are [[nodiscard]]: a declaration left without its end does not compile.
// A choice whose default is none of its options, or that lists an option twice, throws
// std::logic_error when the component type is registered.
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "framework/core/params.h"

namespace cohort {

class Builder;

/// What every declaration has: the spec being filled, and the schema and values it ends in.
template <class Self>
class ParamDecl {
 public:
  /// One-line description, printed by `cohort components`.
  Self doc(std::string text) && {
    spec_.doc = std::move(text);
    return std::move(static_cast<Self&>(*this));
  }

 protected:
  ParamDecl(std::vector<ParamSpec>& schema, const ParamValues& values, std::string name, ParamKind kind)
      : schema_(&schema), values_(&values) {
    spec_.name = std::move(name);
    spec_.kind = kind;
  }
  /// Adds the spec to the schema; returns the graph's value for it, or nullptr when it set none.
  const ParamValue* declare() {
    schema_->push_back(spec_);
    auto it = values_->find(spec_.name);
    return it == values_->end() ? nullptr : &it->second;
  }
  ParamSpec spec_;

 private:
  std::vector<ParamSpec>* schema_;
  const ParamValues* values_;
};

/// A declaration of real numbers with a unit and an allowed range: real, reals, table.
template <class Self>
class MeasuredDecl : public ParamDecl<Self> {
 public:
  /// Physical unit as users read it ("m/s", "rad"); left out when dimensionless.
  Self unit(std::string u) && {
    this->spec_.unit = std::move(u);
    return std::move(static_cast<Self&>(*this));
  }
  /// Allowed values, inclusive (for a list or a table: of each element); unbounded when left out.
  Self range(double min, double max) && {
    this->spec_.min = min, this->spec_.max = max;
    return std::move(static_cast<Self&>(*this));
  }

 protected:
  using ParamDecl<Self>::ParamDecl;
};

/// A real number.
class [[nodiscard]] RealParam : public MeasuredDecl<RealParam> {
 public:
  /// Ends with a default; returns the configured value.
  template <class T>
  double def(T value) && {
    static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>,
                  "a real parameter's default is a number");
    return end(static_cast<double>(value));
  }
  /// Ends a parameter the graph must set; returns its value (reading the schema only: the allowed
  /// value nearest to zero).
  double required() && { return end(std::nullopt); }

 private:
  friend class Builder;
  RealParam(std::vector<ParamSpec>& schema, const ParamValues& values, std::string name)
      : MeasuredDecl(schema, values, std::move(name), ParamKind::Real) {}
  double end(std::optional<double> def);
};

/// An integer.
class [[nodiscard]] IntParam : public ParamDecl<IntParam> {
 public:
  /// Allowed values, inclusive; unbounded when left out.
  template <class A, class B>
  IntParam range(A min, B max) && {
    static_assert(std::is_integral_v<A> && std::is_integral_v<B>, "an integer parameter's range is integers");
    spec_.min = static_cast<double>(min), spec_.max = static_cast<double>(max);
    return std::move(*this);
  }
  /// Ends with a default; returns the configured value.
  template <class T>
  std::int64_t def(T value) && {
    static_assert(std::is_integral_v<T> && !std::is_same_v<T, bool>,
                  "an integer parameter's default is an integer");
    return end(static_cast<std::int64_t>(value));
  }
  /// Ends a parameter the graph must set; returns its value (reading the schema only: the allowed
  /// value nearest to zero).
  std::int64_t required() && { return end(std::nullopt); }

 private:
  friend class Builder;
  IntParam(std::vector<ParamSpec>& schema, const ParamValues& values, std::string name)
      : ParamDecl(schema, values, std::move(name), ParamKind::Int) {}
  std::int64_t end(std::optional<std::int64_t> def);
};

/// true or false; always has a default.
class [[nodiscard]] FlagParam : public ParamDecl<FlagParam> {
 public:
  /// Ends with a default; returns the configured value.
  template <class T>
  bool def(T value) && {
    static_assert(std::is_same_v<T, bool>, "a flag's default is true or false");
    return end(value);
  }

 private:
  friend class Builder;
  FlagParam(std::vector<ParamSpec>& schema, const ParamValues& values, std::string name)
      : ParamDecl(schema, values, std::move(name), ParamKind::Bool) {}
  bool end(bool def);
};

/// A list of real numbers.
class [[nodiscard]] RealsParam : public MeasuredDecl<RealsParam> {
 public:
  /// Ends with a default; returns the configured value.
  std::vector<double> def(std::vector<double> value) && { return end(std::move(value)); }
  /// Ends a parameter the graph must set; returns its value (reading the schema only: empty).
  std::vector<double> required() && { return end(std::nullopt); }

 private:
  friend class Builder;
  RealsParam(std::vector<ParamSpec>& schema, const ParamValues& values, std::string name)
      : MeasuredDecl(schema, values, std::move(name), ParamKind::RealList) {}
  std::vector<double> end(std::optional<std::vector<double>> def);
};

/// Rows of real numbers.
class [[nodiscard]] TableParam : public MeasuredDecl<TableParam> {
 public:
  /// The exact number of values in every row; any when left out.
  TableParam columns(int n) && {
    spec_.row_size = n;
    return std::move(*this);
  }
  /// Ends with a default; returns the configured value.
  Table def(Table value) && { return end(std::move(value)); }
  /// Ends a parameter the graph must set; returns its value (reading the schema only: no rows).
  Table required() && { return end(std::nullopt); }

 private:
  friend class Builder;
  TableParam(std::vector<ParamSpec>& schema, const ParamValues& values, std::string name)
      : MeasuredDecl(schema, values, std::move(name), ParamKind::Table) {}
  Table end(std::optional<Table> def);
};

/// One of a list of named options (a string in graph files), read as the component's own value
/// of type E (an enum, a bool, ...).
template <class E>
class [[nodiscard]] ChoiceParam : public ParamDecl<ChoiceParam<E>> {
 public:
  /// An allowed option: `name` as graph files write it, `value` as the component reads it.
  ChoiceParam option(std::string name, E value) && {
    std::vector<std::string>& names = this->spec_.choices;
    if (std::find(names.begin(), names.end(), name) != names.end())
      throw std::logic_error("parameter '" + this->spec_.name + "' lists option '" + name + "' twice");
    names.push_back(std::move(name));
    meanings_.push_back(value);
    return std::move(*this);
  }
  /// Ends with the option whose value is `value` as the default; returns the configured value.
  E def(E value) && {
    const auto it = std::find(meanings_.begin(), meanings_.end(), value);
    if (it == meanings_.end())
      throw std::logic_error("parameter '" + this->spec_.name + "': its default is none of its options");
    def_ = static_cast<std::size_t>(it - meanings_.begin());
    this->spec_.def = this->spec_.choices[def_];
    return end();
  }
  /// Ends a parameter the graph must set; returns its value (reading the schema only: the first
  /// option's).
  E required() && { return end(); }

 private:
  friend class Builder;
  ChoiceParam(std::vector<ParamSpec>& schema, const ParamValues& values, std::string name)
      : ParamDecl<ChoiceParam<E>>(schema, values, std::move(name), ParamKind::String) {}
  E end() {
    const std::vector<std::string>& names = this->spec_.choices;
    if (names.empty()) throw std::logic_error("parameter '" + this->spec_.name + "' has no options");
    const ParamValue* v = this->declare();
    const std::string* given = v ? std::get_if<std::string>(v) : nullptr;
    for (std::size_t i = 0; given && i < names.size(); ++i)
      if (names[i] == *given) return meanings_[i];
    return meanings_[def_];
  }
  std::vector<E> meanings_;  ///< the component's value of each option, in the order of spec_.choices
  std::size_t def_ = 0;      ///< index of the default option (of the first while required)
};

}  // namespace cohort
