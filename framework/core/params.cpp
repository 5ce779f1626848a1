#include "framework/core/params.h"

#include <cmath>
#include <cstdio>

namespace cohort {

const char* to_string(ParamKind k) {
  switch (k) {
    case ParamKind::Real: return "real";
    case ParamKind::Int: return "int";
    case ParamKind::Bool: return "bool";
    case ParamKind::String: return "string";
    case ParamKind::RealList: return "list of reals";
    case ParamKind::Table: return "table of reals";
  }
  return "?";
}

namespace {
std::string num(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}
bool in_range(double v, double lo, double hi) {
  return std::isfinite(v) && v >= lo && v <= hi;
}
}  // namespace

std::string ParamSpec::range_text() const {
  if (!choices.empty()) {
    std::string s = "one of: ";
    for (std::size_t i = 0; i < choices.size(); ++i) s += (i ? ", " : "") + choices[i];
    return s;
  }
  if (kind == ParamKind::Bool || kind == ParamKind::String) return "";
  if (std::isinf(min) && std::isinf(max)) return "";
  return "[" + num(min) + ", " + num(max) + "]";
}

std::string ParamSpec::check(const ParamValue& v) const {
  const std::string where = "parameter '" + name + "'";
  auto out_of_range = [&](double x) {
    return where + " = " + num(x) + " is out of range; allowed " + range_text() +
           (unit.empty() ? "" : " " + unit);
  };
  switch (kind) {
    case ParamKind::Real: {
      double x;
      if (auto p = std::get_if<double>(&v))
        x = *p;
      else if (auto q = std::get_if<std::int64_t>(&v))
        x = static_cast<double>(*q);
      else
        return where + " expects a real number";
      if (!in_range(x, min, max)) return out_of_range(x);
      return "";
    }
    case ParamKind::Int: {
      auto p = std::get_if<std::int64_t>(&v);
      if (!p) return where + " expects an integer";
      if (!in_range(static_cast<double>(*p), min, max)) return out_of_range(static_cast<double>(*p));
      return "";
    }
    case ParamKind::Bool: return std::holds_alternative<bool>(v) ? "" : where + " expects true or false";
    case ParamKind::String: {
      auto p = std::get_if<std::string>(&v);
      if (!p) return where + " expects a string";
      if (choices.empty()) return "";
      for (const auto& c : choices)
        if (c == *p) return "";
      return where + " = '" + *p + "' is not allowed; expected " + range_text();
    }
    case ParamKind::RealList: {
      auto p = std::get_if<std::vector<double>>(&v);
      if (!p) return where + " expects a list of real numbers";
      for (std::size_t i = 0; i < p->size(); ++i)
        if (!in_range((*p)[i], min, max))
          return where + "[" + std::to_string(i) + "] = " + num((*p)[i]) + " is out of range; allowed " +
                 range_text();
      return "";
    }
    case ParamKind::Table: {
      auto p = std::get_if<Table>(&v);
      if (!p) return where + " expects a list of rows of real numbers";
      for (std::size_t r = 0; r < p->size(); ++r) {
        const auto& row = (*p)[r];
        if (row_size > 0 && static_cast<int>(row.size()) != row_size)
          return where + " row " + std::to_string(r) + " has " + std::to_string(row.size()) +
                 " values; expected " + std::to_string(row_size) + (unit.empty() ? "" : " (" + unit + ")");
        for (std::size_t c = 0; c < row.size(); ++c)
          if (!in_range(row[c], min, max))
            return where + " row " + std::to_string(r) + " column " + std::to_string(c) + " = " +
                   num(row[c]) + " is out of range; allowed " + range_text();
      }
      return "";
    }
  }
  return "";
}

std::string to_text(const ParamValue& v) {
  struct V {
    std::string operator()(double x) const { return num(x); }
    std::string operator()(std::int64_t x) const { return std::to_string(x); }
    std::string operator()(bool x) const { return x ? "true" : "false"; }
    std::string operator()(const std::string& s) const { return "\"" + s + "\""; }
    std::string operator()(const std::vector<double>& l) const {
      std::string s = "[";
      for (std::size_t i = 0; i < l.size(); ++i) s += (i ? ", " : "") + num(l[i]);
      return s + "]";
    }
    std::string operator()(const Table& t) const {
      std::string s = "[";
      for (std::size_t i = 0; i < t.size(); ++i) s += (i ? ", " : "") + (*this)(t[i]);
      return s + "]";
    }
  };
  return std::visit(V{}, v);
}

}  // namespace cohort
