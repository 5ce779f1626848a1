// Typed component parameters: the schema a component declares and the values a graph gives.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace cohort {

/// Rows of numbers, e.g. initial poses [[x, y, theta], ...].
using Table = std::vector<std::vector<double>>;

/// A parameter value as given in a graph file, already checked against its spec.
using ParamValue = std::variant<double, std::int64_t, bool, std::string, std::vector<double>, Table>;

enum class ParamKind { Real, Int, Bool, String, RealList, Table };

/// Name of a kind as users read it in errors and in `cohort components`.
const char* to_string(ParamKind k);

/// What a component declares for one parameter.
struct ParamSpec {
  std::string name;
  ParamKind kind = ParamKind::Real;
  std::string unit;                                       ///< physical unit, "" when dimensionless
  std::string doc;                                        ///< one-line description
  std::optional<ParamValue> def;                          ///< default; none means the graph must set it
  double min = -std::numeric_limits<double>::infinity();  ///< for numbers and list elements
  double max = std::numeric_limits<double>::infinity();
  std::vector<std::string> choices;  ///< allowed strings; empty means any
  int row_size = 0;                  ///< Table: exact number of columns, 0 for any

  bool required() const { return !def.has_value(); }
  /// "[0, 5]", "one of: a, b", "" when unconstrained.
  std::string range_text() const;
  /// Checks v against kind and range; returns "" or a sentence saying what was expected.
  std::string check(const ParamValue& v) const;
};

/// Values by parameter name, as the graph resolved them.
using ParamValues = std::map<std::string, ParamValue>;

/// Writes a value as YAML flow text: 1.5, true, "x", [1, 2], [[1, 2], [3, 4]].
std::string to_text(const ParamValue& v);

}  // namespace cohort
