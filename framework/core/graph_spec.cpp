#include "framework/core/graph_spec.h"

#include "framework/core/msg_type.h"

namespace cohort {

std::string SourceLoc::str() const {
  std::string s = file.empty() ? "<input>" : file;
  if (line > 0) s += ":" + std::to_string(line) + ":" + std::to_string(column);
  return s;
}

const ComponentSpec* GraphSpec::component(const std::string& name) const {
  for (const auto& c : components)
    if (c.name == name) return &c;
  return nullptr;
}

Delivery GraphSpec::delivery_of(const std::string& topic, const MsgType& type) const {
  bool any = false;
  Delivery d = Delivery::State;
  for (const auto* list : {&connections, &external_connections})
    for (const ConnectionSpec& c : *list)
      if (c.from_component + "." + c.from_port == topic) {
        d = strongest(d, c.delivery);  // State, the weakest, asks for nothing more
        any = true;
      }
  return any ? d : type.delivery;
}

}  // namespace cohort
