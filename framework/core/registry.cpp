#include "framework/core/registry.h"

#include <stdexcept>

namespace cohort {

namespace {
// The schema `f` declares with default parameters (the registration doc when it sets none).
ComponentSchema read_schema(const std::string& type, const std::string& doc, const Registry::Factory& f) {
  Builder b(type);
  try {
    f(b);
  } catch (const std::logic_error& e) {
    throw std::logic_error("component type '" + type + "': " + e.what());
  }
  ComponentSchema s = b.take_schema();
  if (s.doc.empty()) s.doc = doc;
  require_unique_names(s);
  return s;
}
}  // namespace

void Registry::add(const std::string& type, const std::string& doc, Factory f) {
  if (entries_.count(type)) throw std::logic_error("component type registered twice: " + type);
  ComponentSchema schema = read_schema(type, doc, f);
  entries_[type] = Entry{doc, std::move(f), std::move(schema)};
}

std::vector<std::string> Registry::types() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : entries_) out.push_back(k);
  return out;
}

const ComponentSchema& Registry::schema(const std::string& type) const {
  return entries_.at(type).schema;
}

std::map<std::string, const MsgType*> Registry::message_types() const {
  std::map<std::string, const MsgType*> m;
  for (const auto& [type, entry] : entries_) {
    const ComponentSchema& s = schema(type);
    for (const auto* ports : {&s.inputs, &s.outputs})
      for (const auto& p : *ports) m[p.type->name] = p.type;
  }
  return m;
}

void Registry::absorb(Registry&& other) {
  for (const auto& [type, entry] : other.entries_)
    if (entries_.count(type)) throw std::logic_error("component type '" + type + "' exists already");
  entries_.merge(other.entries_);
}

Instance Registry::make(const std::string& type, const ParamValues& values) const {
  const Entry& e = entries_.at(type);
  Builder b(type, values);
  Instance inst;
  inst.component = e.factory(b);
  inst.problems = b.problems();
  inst.schema = b.take_schema();
  if (inst.schema.doc.empty()) inst.schema.doc = e.doc;
  return inst;
}

}  // namespace cohort
