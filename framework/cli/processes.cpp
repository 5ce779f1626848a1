#include "framework/cli/processes.h"

#include <cstdio>
#include <stdexcept>

#include "framework/exec/partition.h"

namespace cohort {
namespace {

/// 64-bit FNV-1a over the pieces added, each ended by a separator.
class Hash {
 public:
  void add(const std::string& s) {
    for (const unsigned char c : s) byte(c);
    byte(0x1f);
  }
  std::uint64_t value() const { return h_; }

 private:
  void byte(unsigned char c) {
    h_ ^= c;
    h_ *= 1099511628211ull;
  }
  std::uint64_t h_ = 14695981039346656037ull;
};

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

GraphSpec with_main_process(GraphSpec whole) {
  for (ComponentSpec& c : whole.components)
    if (c.process.empty()) c.process = kMainProcess;
  return whole;
}

std::vector<std::string> process_list(const GraphSpec& whole) {
  return process_names(with_main_process(whole));
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::optional<GraphSpec> process_part(const GraphSpec& whole, const std::string& name,
                                      const Registry& registry, const char* command) {
  const GraphSpec tagged = with_main_process(whole);
  const std::vector<std::string> names = process_names(tagged);
  bool known = false;
  for (const std::string& n : names) known = known || n == name;
  if (!known) {
    std::fprintf(stderr, "%s: error: %s has no process '%s'; its processes: %s\n", command,
                 whole.file.c_str(), name.c_str(), joined(names).c_str());
    return std::nullopt;
  }
  return partition(tagged, name, registry);
}

std::uint64_t run_hash(const GraphSpec& whole) {
  Hash h;
  h.add(whole.clock.mode == ClockMode::Wall ? "wall" : "simulated");
  h.add(std::to_string(whole.clock.step_ns));
  h.add(number(whole.clock.duration_s));
  h.add(std::to_string(whole.clock.seed));
  for (const ComponentSpec& c : with_main_process(whole).components) {
    h.add(c.name);
    h.add(c.type);
    h.add(number(c.rate_hz));
    h.add(c.process);
    for (const auto& [key, value] : c.params) {
      h.add(key);
      h.add(to_text(value));
    }
  }
  for (const ConnectionSpec& c : whole.connections) {
    h.add(c.from_component + "." + c.from_port);
    h.add(c.to_component + "." + c.to_port);
  }
  return h.value();
}

}  // namespace cohort
