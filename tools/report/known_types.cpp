#include "tools/report/known_types.h"

#include "components/all_components.h"

namespace cohort::report {

const MsgTypes& registered_types() {
  static const MsgTypes types = built_in_components().message_types();
  return types;
}

const MsgType* find_msg_type(const MsgTypes& types, const std::string& schema_name) {
  const auto it = types.find(schema_name);
  return it == types.end() ? nullptr : it->second;
}

}  // namespace cohort::report
