#include "framework/core/param_decl.h"

namespace cohort {

namespace {
double nearest_to_zero(double lo, double hi) {
  if (lo <= 0 && hi >= 0) return 0;
  return lo > 0 ? lo : hi;
}
}  // namespace

double RealParam::end(std::optional<double> def) {
  if (def) spec_.def = *def;
  if (const ParamValue* v = declare()) {
    if (auto d = std::get_if<double>(v)) return *d;
    if (auto i = std::get_if<std::int64_t>(v)) return static_cast<double>(*i);
  }
  return def ? *def : nearest_to_zero(spec_.min, spec_.max);
}

std::int64_t IntParam::end(std::optional<std::int64_t> def) {
  if (def) spec_.def = *def;
  if (const ParamValue* v = declare())
    if (auto i = std::get_if<std::int64_t>(v)) return *i;
  return def ? *def : static_cast<std::int64_t>(nearest_to_zero(spec_.min, spec_.max));
}

bool FlagParam::end(bool def) {
  spec_.def = def;
  if (const ParamValue* v = declare())
    if (auto b = std::get_if<bool>(v)) return *b;
  return def;
}

std::vector<double> RealsParam::end(std::optional<std::vector<double>> def) {
  if (def) spec_.def = *def;
  if (const ParamValue* v = declare())
    if (auto l = std::get_if<std::vector<double>>(v)) return *l;
  return def ? std::move(*def) : std::vector<double>{};
}

Table TableParam::end(std::optional<Table> def) {
  if (def) spec_.def = *def;
  if (const ParamValue* v = declare())
    if (auto t = std::get_if<Table>(v)) return *t;
  return def ? std::move(*def) : Table{};
}

}  // namespace cohort
