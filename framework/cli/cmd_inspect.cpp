// cohort check / components / graph: look at graphs and component types without running.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "framework/cli/check_partition.h"
#include "framework/cli/commands.h"
#include "framework/cli/dds_run.h"
#include "framework/cli/load.h"
#include "framework/record/open_or_report.h"

namespace cohort {
namespace {

const char* need_text(Need n) {
  switch (n) {
    case Need::Required: return "required";
    case Need::Optional: return "optional";
    case Need::Many: return "fan-in";
  }
  return "?";
}

std::string pad(const std::string& s, std::size_t w) {
  return s.size() >= w ? s + " " : s + std::string(w - s.size(), ' ');
}

void print_schema(const ComponentSchema& s) {
  std::cout << s.type << ": " << s.doc << "\n";
  char rate[64];
  if (s.rate_hz > 0)
    std::snprintf(rate, sizeof rate, "%g Hz", s.rate_hz);
  else
    std::snprintf(rate, sizeof rate, "every clock step");
  std::cout << "  default rate " << rate << "; "
            << (s.feedthrough ? "direct feedthrough" : "no direct feedthrough") << "\n";
  auto ports = [](const char* title, const std::vector<PortSpec>& ps, bool in) {
    std::cout << "  " << title << ":" << (ps.empty() ? " (none)" : "") << "\n";
    std::size_t w = 0, tw = 0;
    for (const auto& p : ps) w = std::max(w, p.name.size()), tw = std::max(tw, p.type->name.size());
    for (const auto& p : ps)
      std::cout << "    " << pad(p.name, w + 1) << pad(p.type->name, tw + 1)
                << (in ? pad(need_text(p.need), 9) : "") << p.doc << "\n";
  };
  ports("inputs", s.inputs, true);
  ports("outputs", s.outputs, false);
  std::cout << "  parameters:" << (s.params.empty() ? " (none)" : "") << "\n";
  std::size_t w = 0;
  for (const auto& p : s.params) w = std::max(w, p.name.size());
  for (const auto& p : s.params) {
    std::string line = "    " + pad(p.name, w + 1) + pad(to_string(p.kind), 15);
    line += pad(p.def ? "= " + to_text(*p.def) : "(required)", 14);
    std::string extra = p.range_text();
    if (!p.unit.empty()) extra += (extra.empty() ? "" : " ") + p.unit;
    line += pad(extra, 22) + p.doc;
    std::cout << line << "\n";
  }
  if (!s.states.empty()) {
    std::cout << "  state:";
    for (const auto& st : s.states) std::cout << " " << st.name;
    std::cout << "\n";
  }
}

std::string dot_escape(const std::string& s) {
  std::string o;
  for (char c : s) o += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return o;
}

}  // namespace

// The channels of `recording` as the provider of graphs' `external:` inputs; nothing when none
// is named.
static bool open_channels(const char* command, const std::string& recording,
                          std::optional<ExternalChannels>& out) {
  if (recording.empty()) return true;
  record::McapReader reader;
  if (!record::open_or_report(recording, reader, command)) return false;
  out = channels_of(reader, recording);
  return true;
}

void add_check_command(CLI::App& app, const Registry& reg, int& exit_code) {
  struct Args {
    std::vector<std::string> graphs, sets;
    std::string recording;
    bool dds = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("check", "Validate graph files without running them");
  cmd->add_option("graphs", a->graphs, "graph files")->required();
  cmd->add_option("--set", a->sets, "override a parameter: component.param=value; repeatable")
      ->allow_extra_args(false);
  cmd->add_option(
      "--recording", a->recording,
      "MCAP recording whose channels provide the graphs' `external:` inputs (as cohort replay --graph)");
  cmd->add_flag("--dds", a->dds,
                "the graphs' `external:` inputs are read from DDS (as cohort run --dds or --process)")
      ->excludes("--recording");
  cmd->callback([a, &reg, &exit_code] {
    int bad = 0;
    std::optional<ExternalChannels> channels;
    if (!open_channels("check", a->recording, channels)) {
      exit_code = kBadInput;
      return;
    }
    for (const auto& g : a->graphs) {
      LoadOptions o;
      o.overrides = a->sets;
      o.external = a->dds ? std::optional<ExternalChannels>(dds_external_channels(g, reg)) : channels;
      auto spec = load_or_report(g, reg, o);
      if (!spec) {
        ++bad;
        continue;
      }
      std::cout << g << ": ok (" << spec->components.size() << " components, " << spec->connections.size()
                << " connections, " << spec->files.size() << (spec->files.size() == 1 ? " file" : " files");
      if (!spec->external.empty())
        std::cout << ", " << spec->external.size() << " external channels, "
                  << spec->external_connections.size() << " external connections";
      std::cout << ")\n";
      std::cout.flush();
      if (!untagged(*spec) && !check_partition(*spec, reg)) ++bad;
    }
    exit_code = bad ? kBadInput : kOk;
  });
}

void add_components_command(CLI::App& app, const Registry& reg, int& exit_code) {
  auto type = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("components", "List component types, or describe one");
  cmd->add_option("type", *type,
                  "a component type: its ports, parameters (units, defaults, ranges) and rate");
  cmd->callback([type, &reg, &exit_code] {
    if (type->empty()) {
      std::size_t w = 0;
      for (const auto& t : reg.types()) w = std::max(w, t.size());
      for (const auto& t : reg.types()) std::cout << pad(t, w + 2) << reg.schema(t).doc << "\n";
      return;
    }
    if (!reg.has(*type)) {
      const std::string near = closest(*type, reg.types());
      std::cerr << "cohort: error: unknown component type '" << *type << "'"
                << (near.empty() ? "" : " (did you mean '" + near + "'?)") << "\n";
      exit_code = kBadInput;
      return;
    }
    print_schema(reg.schema(*type));
  });
}

void add_graph_command(CLI::App& app, const Registry& reg, int& exit_code) {
  struct Args {
    std::string graph;
    std::vector<std::string> sets;
    std::string recording;
    bool dot = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("graph", "Print the wired graph of a graph file");
  cmd->add_option("graph", a->graph, "graph file")->required();
  cmd->add_option("--set", a->sets, "override a parameter: component.param=value; repeatable")
      ->allow_extra_args(false);
  cmd->add_flag("--dot", a->dot, "Graphviz output (the default and, for now, the only format)");
  cmd->add_option("--recording", a->recording,
                  "MCAP recording whose channels provide the graph's `external:` inputs (drawn dashed)");
  cmd->callback([a, &reg, &exit_code] {
    LoadOptions o;
    o.overrides = a->sets;
    if (!open_channels("graph", a->recording, o.external)) {
      exit_code = kBadInput;
      return;
    }
    auto spec = load_or_report(a->graph, reg, o);
    if (!spec) {
      exit_code = kBadInput;
      return;
    }
    std::cout << "digraph cohort {\n  rankdir=LR;\n  node [shape=box, fontname=\"Helvetica\"];\n"
              << "  edge [fontname=\"Helvetica\", fontsize=10];\n";
    for (const auto& c : spec->components) {
      const ComponentSchema& s = reg.schema(c.type);
      char rate[32];
      std::snprintf(rate, sizeof rate, "%g Hz", c.rate_hz);
      std::cout << "  \"" << dot_escape(c.name) << "\" [label=\"" << dot_escape(c.name) << "\\n"
                << dot_escape(c.type) << " @ " << rate << "\""
                << (s.feedthrough ? "" : ", style=bold, shape=box3d") << "];\n";
    }
    for (const auto& e : spec->connections)
      std::cout << "  \"" << dot_escape(e.from_component) << "\" -> \"" << dot_escape(e.to_component)
                << "\" [label=\"" << dot_escape(e.from_port) << " -> " << dot_escape(e.to_port) << "\"];\n";
    // External producers: dashed, named as their provider names them.
    std::set<std::string> external;
    for (const auto& e : spec->external_connections)
      if (external.insert(e.from_component).second)
        std::cout << "  \"" << dot_escape(e.from_component) << "\" [label=\"" << dot_escape(e.from_component)
                  << "\\n(external)\", style=dashed, shape=ellipse];\n";
    for (const auto& e : spec->external_connections)
      std::cout << "  \"" << dot_escape(e.from_component) << "\" -> \"" << dot_escape(e.to_component)
                << "\" [style=dashed, label=\"" << dot_escape(e.from_port) << " -> " << dot_escape(e.to_port)
                << "\"];\n";
    std::cout << "}\n";
  });
}

}  // namespace cohort
