// cohort idl [TYPE...]: the OMG IDL of message types, for users' own DDS programs (C via idlc,
// Python cyclonedds, ROS 2-style tools).
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "framework/cli/commands.h"
#include "framework/dds/idl.h"
#include "framework/graph/diagnostics.h"

namespace cohort {

void add_idl_command(CLI::App& app, const Registry& reg, int& exit_code) {
  auto names = std::make_shared<std::vector<std::string>>();
  CLI::App* cmd = app.add_subcommand(
      "idl", "Print the IDL of message types (default: every type a registered component reads or writes)");
  cmd->add_option("type", *names, "message type by IDL name, e.g. cohort::msgs::Scalar");
  cmd->callback([names, &reg, &exit_code] {
    const std::map<std::string, const MsgType*> known = reg.message_types();
    std::vector<const MsgType*> types;
    if (names->empty())
      for (const auto& [name, t] : known) types.push_back(t);
    std::vector<std::string> all;
    for (const auto& [name, t] : known) all.push_back(name);
    for (const std::string& n : *names) {
      const auto it = known.find(n);
      if (it == known.end()) {
        const std::string near = closest(n, all);
        std::cerr << "cohort idl: error: no registered component reads or writes a message type '" << n << "'"
                  << (near.empty() ? " (`cohort idl` prints them all)" : " (did you mean '" + near + "'?)")
                  << "\n";
        exit_code = kBadInput;
        return;
      }
      types.push_back(it->second);
    }
    std::cout << dds::dds_idl(types);
  });
}

}  // namespace cohort
