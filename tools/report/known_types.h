// The message types a recording's schemas may name: cohort's own (components/msgs), looked up by
// schema name so a recording is decoded without knowing which graph wrote it.
#pragma once

#include <string>

#include "framework/core/msg_type.h"

namespace cohort::report {

/// The MsgType whose IDL name is `schema_name` ("cohort::msgs::TeamStates"), or nullptr when
/// the type is not one of components/msgs.
const MsgType* find_msg_type(const std::string& schema_name);

}  // namespace cohort::report
