// The message types a recording's schemas may name, looked up by schema name so a recording is
// decoded without knowing which graph wrote it: the types of the ports of every registered
// component, so a type is known as soon as a component declares a port of it.
#pragma once

#include <map>
#include <string>

#include "framework/core/msg_type.h"
#include "framework/core/registry.h"

namespace cohort::report {

/// Message types by IDL name ("cohort::msgs::TeamStates").
using MsgTypes = std::map<std::string, const MsgType*>;

/// Registry::message_types() of every component this binary registers (register_all_components),
/// built on first use.
const MsgTypes& registered_types();

/// The type named `schema_name` in `types`, or nullptr.
const MsgType* find_msg_type(const MsgTypes& types, const std::string& schema_name);

}  // namespace cohort::report
