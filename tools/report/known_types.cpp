#include "tools/report/known_types.h"

#include "components/all_components.h"

namespace cohort::report {

MsgTypes port_types(const Registry& reg) {
  MsgTypes types;
  for (const auto& t : reg.types()) {
    const ComponentSchema& s = reg.schema(t);
    for (const auto* ports : {&s.inputs, &s.outputs})
      for (const auto& p : *ports) types.emplace(p.type->name, p.type);
  }
  return types;
}

const MsgTypes& registered_types() {
  static const MsgTypes types = [] {
    Registry reg;
    register_all_components(reg);
    return port_types(reg);
  }();
  return types;
}

const MsgType* find_msg_type(const MsgTypes& types, const std::string& schema_name) {
  const auto it = types.find(schema_name);
  return it == types.end() ? nullptr : it->second;
}

}  // namespace cohort::report
