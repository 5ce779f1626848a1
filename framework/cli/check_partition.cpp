#include "framework/cli/check_partition.h"

#include <cstdio>
#include <stdexcept>

#include "framework/cli/processes.h"
#include "framework/dds/lockstep_status.h"
#include "framework/exec/partition.h"
#include "framework/exec/tick_order.h"

namespace cohort {
namespace {

/// The step order of a process's part checked against the executor's rules.
void check_order(const GraphSpec& part, const Registry& registry) {
  tick_order(part, [&](const std::string& name) {
    if (const ComponentSpec* c = part.component(name)) return registry.schema(c->type).feedthrough;
    for (const ExternalSpec& x : part.external)
      if (x.topic.substr(0, x.topic.find('.')) == name) return x.feedthrough;
    throw std::invalid_argument("the step order names '" + name + "', which the part does not have");
  });
}

}  // namespace

bool untagged(const GraphSpec& spec) {
  for (const ComponentSpec& c : spec.components)
    if (!c.process.empty()) return false;
  return true;
}

bool check_partition(const GraphSpec& spec, const Registry& registry) {
  const GraphSpec whole = with_main_process(spec);
  const auto known = registry.message_types();
  bool ok = true;
  auto error = [&](const std::string& what) {
    std::fprintf(stderr, "%s: error: %s\n", spec.file.c_str(), what.c_str());
    ok = false;
  };
  const std::vector<CrossTopic> cross = cross_topics(whole, registry);
  for (const CrossTopic& t : cross) {
    const auto k = t.type ? known.find(t.type->name) : known.end();
    if (k == known.end() || k->second != t.type || !t.type->idl)
      error(t.topic + " is read by " + joined(t.consumers) + " from process " + t.process +
            ", but its type " + (t.type ? t.type->name : std::string("?")) +
            " is not a registered message type with an IDL, so it cannot be a DDS topic");
  }
  const std::vector<std::string> names = process_names(whole);
  for (const std::string& p : names) {
    std::size_t exports = 0;
    for (const CrossTopic& t : cross) exports += t.process == p ? 1 : 0;
    if (exports > dds::kMaxLockstepExports)
      error("process " + p + " exports " + std::to_string(exports) + " topics to other processes; at most " +
            std::to_string(dds::kMaxLockstepExports) + " are supported");
    try {
      check_order(partition(whole, p, registry), registry);
    } catch (const std::exception& e) {
      error("process " + p + ": " + e.what());
    }
  }
  if (ok)
    std::printf(
        "  %zu processes: %s; %zu topics read across processes (DDS topics cohort/<component>/<port>)\n",
        names.size(), joined(names).c_str(), cross.size());
  return ok;
}

}  // namespace cohort
