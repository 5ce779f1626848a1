#include "framework/core/registry.h"

#include <stdexcept>

namespace cohort {

void Registry::add(const std::string& type, const std::string& doc, Factory f) {
  if (entries_.count(type)) throw std::logic_error("component type registered twice: " + type);
  entries_[type] = Entry{doc, std::move(f), nullptr};
}

std::vector<std::string> Registry::types() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : entries_) out.push_back(k);
  return out;
}

const ComponentSchema& Registry::schema(const std::string& type) const {
  const Entry& e = entries_.at(type);
  if (!e.schema) {
    Builder b(type);
    auto c = e.factory(b);
    auto s = b.take_schema();
    if (s.doc.empty()) s.doc = e.doc;
    e.schema = std::make_unique<ComponentSchema>(std::move(s));
  }
  return *e.schema;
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
