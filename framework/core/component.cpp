#include "framework/core/component.h"

#include <algorithm>
#include <cmath>

namespace cohort {

namespace {
template <class V>
const PortSpec* find_port(const V& ports, const std::string& n) {
  for (const auto& p : ports)
    if (p.name == n) return &p;
  return nullptr;
}
double nearest_to_zero(double lo, double hi) {
  if (lo <= 0 && hi >= 0) return 0;
  return lo > 0 ? lo : hi;
}
}  // namespace

const PortSpec* ComponentSchema::input(const std::string& n) const {
  return find_port(inputs, n);
}
const PortSpec* ComponentSchema::output(const std::string& n) const {
  return find_port(outputs, n);
}
const ParamSpec* ComponentSchema::param(const std::string& n) const {
  for (const auto& p : params)
    if (p.name == n) return &p;
  return nullptr;
}

Builder::Builder(std::string type, ParamValues values) : values_(std::move(values)) {
  schema_.type = std::move(type);
}

const ParamValue* Builder::find(const std::string& name) const {
  auto it = values_.find(name);
  return it == values_.end() ? nullptr : &it->second;
}

double Builder::real(const std::string& name, std::optional<double> def, const std::string& unit, double min,
                     double max, const std::string& doc) {
  ParamSpec s;
  s.name = name, s.kind = ParamKind::Real, s.unit = unit, s.doc = doc, s.min = min, s.max = max;
  if (def) s.def = *def;
  schema_.params.push_back(s);
  if (const ParamValue* v = find(name)) {
    if (auto d = std::get_if<double>(v)) return *d;
    if (auto i = std::get_if<std::int64_t>(v)) return static_cast<double>(*i);
  }
  return def ? *def : nearest_to_zero(min, max);
}

std::int64_t Builder::integer(const std::string& name, std::optional<std::int64_t> def, std::int64_t min,
                              std::int64_t max, const std::string& doc) {
  ParamSpec s;
  s.name = name, s.kind = ParamKind::Int, s.doc = doc;
  s.min = static_cast<double>(min), s.max = static_cast<double>(max);
  if (def) s.def = *def;
  schema_.params.push_back(s);
  if (const ParamValue* v = find(name))
    if (auto i = std::get_if<std::int64_t>(v)) return *i;
  return def ? *def
             : static_cast<std::int64_t>(nearest_to_zero(static_cast<double>(min), static_cast<double>(max)));
}

bool Builder::flag(const std::string& name, bool def, const std::string& doc) {
  ParamSpec s;
  s.name = name, s.kind = ParamKind::Bool, s.doc = doc, s.def = def;
  schema_.params.push_back(s);
  if (const ParamValue* v = find(name))
    if (auto b = std::get_if<bool>(v)) return *b;
  return def;
}

std::string Builder::text(const std::string& name, std::optional<std::string> def,
                          std::vector<std::string> choices, const std::string& doc) {
  ParamSpec s;
  s.name = name, s.kind = ParamKind::String, s.doc = doc, s.choices = std::move(choices);
  if (def) s.def = *def;
  schema_.params.push_back(s);
  if (const ParamValue* v = find(name))
    if (auto t = std::get_if<std::string>(v)) return *t;
  if (def) return *def;
  return s.choices.empty() ? std::string() : s.choices.front();
}

std::vector<double> Builder::reals(const std::string& name, std::optional<std::vector<double>> def,
                                   const std::string& unit, double min, double max, const std::string& doc) {
  ParamSpec s;
  s.name = name, s.kind = ParamKind::RealList, s.unit = unit, s.doc = doc, s.min = min, s.max = max;
  if (def) s.def = *def;
  schema_.params.push_back(s);
  if (const ParamValue* v = find(name))
    if (auto l = std::get_if<std::vector<double>>(v)) return *l;
  return def ? *def : std::vector<double>{};
}

Table Builder::table(const std::string& name, std::optional<Table> def, int row_size, const std::string& unit,
                     double min, double max, const std::string& doc) {
  ParamSpec s;
  s.name = name, s.kind = ParamKind::Table, s.unit = unit, s.doc = doc, s.min = min, s.max = max;
  s.row_size = row_size;
  if (def) s.def = *def;
  schema_.params.push_back(s);
  if (const ParamValue* v = find(name))
    if (auto t = std::get_if<Table>(v)) return *t;
  return def ? *def : Table{};
}

}  // namespace cohort
