#include "framework/core/component.h"

#include <stdexcept>

namespace cohort {

namespace {
template <class V>
const PortSpec* find_port(const V& ports, const std::string& n) {
  for (const auto& p : ports)
    if (p.name == n) return &p;
  return nullptr;
}
template <class V>
const std::string* repeated_name(const V& specs) {
  for (std::size_t i = 0; i < specs.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (specs[j].name == specs[i].name) return &specs[i].name;
  return nullptr;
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

void require_unique_names(const ComponentSchema& s) {
  auto check = [&s](const std::string* name, const char* what) {
    if (name)
      throw std::logic_error("component type '" + s.type + "' declares " + what + " '" + *name + "' twice");
  };
  check(repeated_name(s.inputs), "input");
  check(repeated_name(s.outputs), "output");
  check(repeated_name(s.params), "parameter");
}

Builder::Builder(std::string type, ParamValues values) : values_(std::move(values)) {
  schema_.type = std::move(type);
}

}  // namespace cohort
