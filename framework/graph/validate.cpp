// Checking a graph against the registry: types, parameters, rates, connections, loops.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>

#include "framework/core/schedule.h"
#include "framework/graph/connection_patterns.h"
#include "framework/graph/raw_graph.h"

namespace cohort {
namespace {

bool parse_real(const YamlNode& n, double& out) {
  if (!n.is_scalar() || !n.plain || n.text.empty()) return false;
  const std::string& t = n.text;
  if (t == ".inf" || t == "+.inf") return out = INFINITY, true;
  if (t == "-.inf") return out = -INFINITY, true;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(t.c_str(), &end);
  return errno == 0 && end == t.c_str() + t.size() && std::isfinite(out);
}

bool parse_int(const YamlNode& n, std::int64_t& out) {
  if (!n.is_scalar() || !n.plain || n.text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtoll(n.text.c_str(), &end, 10);
  return errno == 0 && end == n.text.c_str() + n.text.size();
}

bool parse_bool(const YamlNode& n, bool& out) {
  if (!n.is_scalar() || !n.plain) return false;
  const std::string& t = n.text;
  if (t == "true" || t == "True" || t == "TRUE") return out = true, true;
  if (t == "false" || t == "False" || t == "FALSE") return out = false, true;
  return false;
}

std::string shown(const YamlNode& n) {
  if (n.is_scalar()) return n.plain ? "'" + n.text + "'" : "the string \"" + n.text + "\"";
  return n.kind_name();
}

/// Converts a node to a value of the spec's kind; on failure reports where and returns false.
bool to_value(const YamlNode& n, const ParamSpec& spec, ParamValue& out, Diagnostics& diag) {
  if (n.poisoned) return false;
  auto bad = [&](const SourceLoc& loc, const std::string& what) {
    diag.error(loc, "parameter '" + spec.name + "' expects " + what + ", got " + shown(n));
    return false;
  };
  switch (spec.kind) {
    case ParamKind::Real: {
      double v;
      if (!parse_real(n, v)) return bad(n.loc, "a real number");
      out = v;
      return true;
    }
    case ParamKind::Int: {
      std::int64_t v;
      if (!parse_int(n, v)) return bad(n.loc, "an integer");
      out = v;
      return true;
    }
    case ParamKind::Bool: {
      bool v;
      if (!parse_bool(n, v)) return bad(n.loc, "true or false");
      out = v;
      return true;
    }
    case ParamKind::String:
      if (!n.is_scalar()) return bad(n.loc, "a string");
      out = n.text;
      return true;
    case ParamKind::RealList: {
      if (!n.is_seq()) return bad(n.loc, "a list of real numbers like [1.0, 2.0]");
      std::vector<double> l;
      for (const auto& item : n.items) {
        double v;
        if (!parse_real(item, v)) {
          diag.error(item.loc,
                     "parameter '" + spec.name + "' expects real numbers in its list, got " + shown(item));
          return false;
        }
        l.push_back(v);
      }
      out = std::move(l);
      return true;
    }
    case ParamKind::Table: {
      if (!n.is_seq()) return bad(n.loc, "a list of rows like [[1.0, 2.0], [3.0, 4.0]]");
      Table t;
      for (const auto& row : n.items) {
        if (!row.is_seq()) {
          diag.error(row.loc, "parameter '" + spec.name + "' expects each row to be a list of numbers, got " +
                                  shown(row));
          return false;
        }
        std::vector<double> r;
        for (const auto& item : row.items) {
          double v;
          if (!parse_real(item, v)) {
            diag.error(item.loc,
                       "parameter '" + spec.name + "' expects real numbers in its rows, got " + shown(item));
            return false;
          }
          r.push_back(v);
        }
        t.push_back(std::move(r));
      }
      out = std::move(t);
      return true;
    }
  }
  return false;
}

/// A process name: a letter or '_', then letters, digits or '_' (it becomes part of DDS topic
/// names, which take no '-', and a command-line word).
bool valid_identifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

bool valid_name(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

std::string list(const std::vector<PortSpec>& ports) {
  if (ports.empty()) return "(none)";
  std::string s;
  for (const auto& p : ports) s += (s.empty() ? "" : ", ") + p.name;
  return s;
}

std::string port_names(const std::vector<PortSpec>& ports, std::vector<std::string>& out) {
  for (const auto& p : ports) out.push_back(p.name);
  return list(ports);
}

struct Endpoint {
  int component = -1;
  const PortSpec* port = nullptr;
  int port_index = -1;
  int external = -1;              ///< index in GraphSpec::external when the source is an external channel
  const MsgType* type = nullptr;  ///< what it carries (null: unknown, not checked)
};

class Validator {
 public:
  Validator(const RawGraph& raw, const Registry& reg, const ExternalChannels* provider, GraphSpec& out,
            Diagnostics& diag)
      : raw_(raw), reg_(reg), provider_(provider), out_(out), diag_(diag) {}

  void run(const std::vector<std::string>& overrides) {
    out_.file = raw_.file;
    out_.files = raw_.files;
    out_.source_text = raw_.source_text;
    out_.overrides = overrides;
    comps_ = raw_.components;
    clock_ = raw_.clock;
    apply_overrides(overrides);
    read_clock();
    read_components();
    read_external();
    read_connections();
    check_required_inputs();
    check_loops();
  }

 private:
  // --- --set -------------------------------------------------------------------------------
  void apply_overrides(const std::vector<std::string>& overrides) {
    for (const auto& o : overrides) {
      const SourceLoc loc{"--set " + o, 0, 0};
      const std::size_t eq = o.find('=');
      const std::size_t dot = o.find('.');
      if (eq == std::string::npos || dot == std::string::npos || dot > eq || dot == 0 || dot + 1 == eq) {
        diag_.error(loc, "expected component.param=value (or clock.key=value)");
        continue;
      }
      const std::string comp = o.substr(0, dot), key = o.substr(dot + 1, eq - dot - 1);
      YamlNode value;
      if (!parse_yaml(o.substr(eq + 1), "--set " + o, value, diag_)) continue;
      value.loc = loc;
      if (comp == "clock") {
        if (clock_.kind == YamlNode::Null) clock_.kind = YamlNode::Map, clock_.loc = loc;
        set_entry(clock_.entries, key, value, loc);
        continue;
      }
      RawComponent* target = nullptr;
      std::vector<std::string> names;
      for (auto& c : comps_) {
        names.push_back(c.name.text);
        if (c.name.text == comp) target = &c;
      }
      if (!target) {
        const std::string near = closest(comp, names);
        diag_.error(loc, "no component named '" + comp + "'" +
                             (near.empty() ? "" : " (did you mean '" + near + "'?)"));
        continue;
      }
      set_entry(target->params, key, value, loc);
    }
  }
  static void set_entry(std::vector<std::pair<YamlNode, YamlNode>>& entries, const std::string& key,
                        const YamlNode& value, const SourceLoc& loc) {
    for (auto& [k, v] : entries)
      if (k.text == key) {
        v = value;
        return;
      }
    YamlNode k;
    k.kind = YamlNode::Scalar, k.text = key, k.loc = loc;
    entries.emplace_back(k, value);
  }

  // --- clock -------------------------------------------------------------------------------
  void read_clock() {
    if (clock_.kind == YamlNode::Null) return;  // defaults
    if (!clock_.is_map()) {
      diag_.error(clock_.loc, "'clock' must be a mapping {mode, step, duration, seed}");
      return;
    }
    for (const auto& [k, v] : clock_.entries) {
      if (k.text == "mode") {
        if (v.is_scalar() && v.text == "simulated")
          out_.clock.mode = ClockMode::Simulated;
        else if (v.is_scalar() && v.text == "wall")
          out_.clock.mode = ClockMode::Wall;
        else
          diag_.error(v.loc, "clock.mode must be 'simulated' or 'wall', got " + shown(v));
      } else if (k.text == "step") {
        double s;
        if (!parse_real(v, s) || s <= 0 || s > 10) {
          diag_.error(v.loc, "clock.step must be a time in seconds in (0, 10], got " + shown(v));
          continue;
        }
        const double ns = s * 1e9;
        if (ns < 1 || std::fabs(ns - std::round(ns)) > 1e-6 * ns) {
          diag_.error(v.loc, "clock.step must be a whole number of nanoseconds, got " + shown(v));
          continue;
        }
        out_.clock.step_ns = static_cast<std::int64_t>(std::llround(ns));
      } else if (k.text == "duration") {
        double d;
        if (!parse_real(v, d) || d < 0)
          diag_.error(v.loc, "clock.duration must be seconds >= 0, got " + shown(v));
        else
          out_.clock.duration_s = d;
      } else if (k.text == "seed") {
        std::int64_t s;
        if (!parse_int(v, s) || s < 0)
          diag_.error(v.loc, "clock.seed must be an integer >= 0, got " + shown(v));
        else
          out_.clock.seed = static_cast<std::uint64_t>(s);
      } else {
        diag_.error(k.loc, "unknown clock key '" + k.text + "'; expected mode, step, duration, seed");
      }
    }
  }

  // --- components --------------------------------------------------------------------------
  void read_components() {
    std::map<std::string, const RawComponent*> seen;
    const auto types = reg_.types();
    for (const auto& rc : comps_) {
      ComponentSpec spec;
      spec.loc = rc.loc;
      spec.name = rc.name.text;
      spec.type = rc.type.text;
      spec.process = rc.process.is_scalar() ? rc.process.text : "";
      out_.components.push_back(spec);
      schemas_.push_back(nullptr);
      ComponentSpec& cs = out_.components.back();

      if (rc.name.kind != YamlNode::Null) {
        if (!rc.name.is_scalar() || !valid_name(rc.name.text)) {
          diag_.error(rc.name.loc,
                      "component name " + shown(rc.name) + " must use letters, digits, '_' or '-'");
        } else if (auto it = seen.find(rc.name.text); it != seen.end()) {
          duplicate_name(rc, *it->second);
        } else {
          seen[rc.name.text] = &rc;
        }
      }
      if (rc.process.kind != YamlNode::Null &&
          (!rc.process.is_scalar() || !valid_identifier(rc.process.text)))
        diag_.error(rc.process.loc,
                    "process name " +
                        (rc.process.is_scalar() ? "'" + rc.process.text + "'" : shown(rc.process)) +
                        " must be an identifier: a letter or '_', then letters, digits or '_'");
      if (rc.type.kind == YamlNode::Null) continue;
      if (!reg_.has(rc.type.text)) {
        const std::string near = closest(rc.type.text, types);
        diag_.error(rc.type.loc, "unknown component type '" + rc.type.text + "'" +
                                     (near.empty() ? "; `cohort components` lists the types"
                                                   : " (did you mean '" + near + "'?)"));
        continue;
      }
      const ComponentSchema& schema = reg_.schema(rc.type.text);
      schemas_.back() = &schema;
      read_params(rc, schema, cs);
      read_rate(rc, schema, cs);
    }
  }

  /// A second component of the same name; one that an include repeated over a list made is
  /// reported once at the list's item that made it.
  void duplicate_name(const RawComponent& rc, const RawComponent& first) {
    duplicates_.insert(rc.name.text);
    if (rc.repeat_item.line == 0) {
      diag_.error(rc.name.loc,
                  "duplicate component name '" + rc.name.text + "' (first at " + first.name.loc.str() + ")");
      return;
    }
    if (!reported_items_.insert(rc.repeat_item.str()).second) return;
    const std::string made_first = first.repeat_item.line > 0
                                       ? "the item at " + first.repeat_item.str() + " made"
                                       : "the graph has at " + first.name.loc.str();
    diag_.error(rc.repeat_item, "this 'for_each' item makes a component '" + rc.name.text + "' (" +
                                    rc.name.loc.str() + ") that " + made_first +
                                    " already: the items must differ where they name components");
  }

  void read_params(const RawComponent& rc, const ComponentSchema& schema, ComponentSpec& cs) {
    bool ok = true;
    given_.clear();
    std::vector<std::string> names;
    for (const auto& p : schema.params) names.push_back(p.name);
    std::map<std::string, SourceLoc> where;
    for (const auto& [k, v] : rc.params) {
      const ParamSpec* p = schema.param(k.text);
      if (!p) {
        const std::string near = closest(k.text, names);
        diag_.error(k.loc, "unknown parameter '" + k.text + "' for " + schema.type +
                               (near.empty() ? "; `cohort components " + schema.type + "` lists them"
                                             : " (did you mean '" + near + "'?)"));
        ok = false;
        continue;
      }
      given_.insert(k.text);
      ParamValue value;
      if (!to_value(v, *p, value, diag_)) {
        ok = false;
        continue;
      }
      const std::string problem = p->check(value);
      if (!problem.empty()) {
        diag_.error(v.loc, problem);
        ok = false;
        continue;
      }
      cs.params[k.text] = std::move(value);
      where[k.text] = v.loc;
    }
    for (const auto& p : schema.params)
      if (p.required() && !cs.params.count(p.name) && !given_.count(p.name)) {
        diag_.error(rc.loc, "component '" + cs.name + "' (" + schema.type + ") needs parameter '" + p.name +
                                "' (" + to_string(p.kind) +
                                (p.range_text().empty() ? "" : ", " + p.range_text()) +
                                (p.unit.empty() ? "" : ", " + p.unit) + "): " + p.doc);
        ok = false;
      }
    if (!ok) return;
    // The component itself may find combinations of values it cannot work with.
    const Instance inst = reg_.make(schema.type, cs.params);
    for (const auto& pr : inst.problems) {
      auto it = where.find(pr.param);
      diag_.error(it != where.end() ? it->second : rc.loc, "parameter '" + pr.param + "': " + pr.message);
    }
  }

  void read_rate(const RawComponent& rc, const ComponentSchema& schema, ComponentSpec& cs) {
    const double step_s = static_cast<double>(out_.clock.step_ns) * 1e-9;
    double rate = schema.rate_hz > 0 ? schema.rate_hz : 1.0 / step_s;
    SourceLoc loc = rc.loc;
    std::string origin = "its default rate";
    if (rc.rate.kind != YamlNode::Null) {
      if (!parse_real(rc.rate, rate) || rate <= 0) {
        diag_.error(rc.rate.loc, "rate must be a positive frequency in Hz, got " + shown(rc.rate));
        return;
      }
      loc = rc.rate.loc;
      origin = "rate";
    }
    cs.rate_hz = rate;
    const double ticks = 1.0 / (rate * step_s);
    if (ticks < 1 - 1e-9) {
      char buf[256];
      std::snprintf(buf, sizeof buf,
                    "%s %g Hz of '%s' is faster than the clock allows: the step is %g ms, so at most %g Hz",
                    origin.c_str(), rate, cs.name.c_str(), step_s * 1e3, 1.0 / step_s);
      diag_.error(loc, buf);
    } else if (std::fabs(ticks - std::round(ticks)) > 1e-6 * ticks) {
      char buf[256];
      std::snprintf(
          buf, sizeof buf,
          "%s %g Hz of '%s' gives a period of %g ms, which is not a whole multiple of the clock step "
          "%g ms; use %g Hz divided by a whole number",
          origin.c_str(), rate, cs.name.c_str(), 1e3 / rate, step_s * 1e3, 1.0 / step_s);
      diag_.error(loc, buf);
    }
  }

  // --- external channels -------------------------------------------------------------------
  /// Checks one `external:` entry; returns its spec, or nullopt after reporting why not.
  std::optional<ExternalSpec> external_entry(const YamlNode& item,
                                             const std::map<std::string, const MsgType*>& types,
                                             const std::vector<std::string>& channel_names) {
    const std::size_t dot = item.is_scalar() ? item.text.find('.') : std::string::npos;
    if (dot == std::string::npos || dot == 0 || dot + 1 == item.text.size()) {
      diag_.error(item.loc, "expected an external channel component.port, got " + shown(item));
      return std::nullopt;
    }
    const std::string producer = item.text.substr(0, dot);
    if (auto it = external_index_.find(item.text); it != external_index_.end()) {
      diag_.error(item.loc, "'" + item.text + "' is listed twice in 'external' (first at " +
                                out_.external[it->second].loc.str() + ")");
      return std::nullopt;
    }
    bool inside = false;
    for (const auto& c : out_.components) inside = inside || c.name == producer;
    if (inside) {
      rejected_.insert(item.text);
      diag_.error(item.loc, "'" + producer +
                                "' is a component of this graph; an external channel comes from a "
                                "producer the graph does not declare (connect " +
                                item.text + " directly)");
      return std::nullopt;
    }
    ExternalSpec r;
    r.topic = item.text;
    r.loc = item.loc;
    if (!provider_) return r;
    const std::string* schema = nullptr;
    for (const auto& ch : provider_->channels)
      if (ch.first == item.text) schema = &ch.second;
    if (!schema) {
      rejected_.insert(item.text);
      const std::string near = closest(item.text, channel_names);
      diag_.error(item.loc,
                  provider_->name + " has no channel '" + item.text + "'" +
                      (near.empty() ? "; " + provider_->listing : " (did you mean '" + near + "'?)"));
      return std::nullopt;
    }
    auto t = types.find(*schema);
    if (t == types.end()) {
      rejected_.insert(item.text);
      diag_.error(item.loc, "channel '" + item.text + "' of " + provider_->name + " carries '" + *schema +
                                "', which no registered component reads or writes");
      return std::nullopt;
    }
    r.type = t->second;
    return r;
  }

  void read_external() {
    const YamlNode& list = raw_.external;
    if (list.kind == YamlNode::Null) return;
    if (!list.is_seq()) {
      diag_.error(list.loc,
                  "'external' must be a list of channels provided from outside like [plant.states], got " +
                      shown(list));
      return;
    }
    std::map<std::string, const MsgType*> types;
    std::vector<std::string> channel_names;
    if (provider_) {
      types = reg_.message_types();
      for (const auto& ch : provider_->channels) channel_names.push_back(ch.first);
    }
    std::string listed;
    for (const auto& item : list.items) {
      if (item.poisoned) continue;
      std::optional<ExternalSpec> r = external_entry(item, types, channel_names);
      if (!r) continue;
      external_index_[r->topic] = static_cast<int>(out_.external.size());
      out_.external.push_back(std::move(*r));
      listed += (listed.empty() ? "" : ", ") + item.text;
    }
    if (!provider_ && !listed.empty())
      diag_.error(raw_.external_key, "this graph reads external channels (" + listed +
                                         ") and runs only where something provides them, such as a "
                                         "recording: cohort replay FILE --graph " +
                                         raw_.file + " (check it with cohort check " + raw_.file +
                                         " --recording FILE)");
  }

  // --- connections -------------------------------------------------------------------------
  bool endpoint(const YamlNode& n, bool output, Endpoint& e) {
    if (!n.is_scalar()) {
      diag_.error(n.loc,
                  std::string("expected component.") + (output ? "output" : "input") + ", got " + shown(n));
      return false;
    }
    const std::size_t dot = n.text.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == n.text.size()) {
      diag_.error(n.loc, std::string("expected component.") + (output ? "output" : "input") + ", got '" +
                             n.text + "'");
      return false;
    }
    const std::string comp = n.text.substr(0, dot), port = n.text.substr(dot + 1);
    std::vector<std::string> names;
    for (std::size_t i = 0; i < out_.components.size(); ++i) {
      names.push_back(out_.components[i].name);
      if (out_.components[i].name == comp) e.component = static_cast<int>(i);
    }
    if (e.component < 0 && output && rejected_.count(n.text)) return false;  // reported at its entry
    if (e.component < 0 && output) {
      if (auto it = external_index_.find(n.text); it != external_index_.end()) {
        e.external = it->second;
        e.type = out_.external[it->second].type;
        return true;
      }
    }
    if (e.component < 0) {
      if (raw_.external.kind != YamlNode::Null || provider_) {
        // The graph reads external channels: the name may also be a misspelt or unlisted one.
        std::vector<std::string> topics;
        for (const auto& r : out_.external) topics.push_back(r.topic);
        std::string near = output ? closest(n.text, topics) : "";
        if (near.empty()) near = closest(comp, names);
        diag_.error(n.loc,
                    "no component named '" + comp + "'" +
                        (output ? " and no external channel '" + n.text + "'" : std::string()) +
                        (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                        (output ? "; a channel provided from outside must be listed under 'external'" : ""));
        return false;
      }
      const std::string near = closest(comp, names);
      diag_.error(n.loc, "no component named '" + comp + "'" +
                             (near.empty() ? "" : " (did you mean '" + near + "'?)"));
      return false;
    }
    const ComponentSchema* schema = schemas_[e.component];
    if (!schema) return false;  // its type was already reported
    const auto& ports = output ? schema->outputs : schema->inputs;
    for (std::size_t i = 0; i < ports.size(); ++i)
      if (ports[i].name == port) e.port = &ports[i], e.port_index = static_cast<int>(i);
    if (!e.port) {
      std::vector<std::string> pn;
      const std::string all = port_names(ports, pn);
      const std::string near = closest(port, pn);
      diag_.error(n.loc, "'" + comp + "' (" + schema->type + ") has no " + (output ? "output" : "input") +
                             " '" + port + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                             "; its " + (output ? "outputs" : "inputs") + ": " + all);
      return false;
    }
    e.type = e.port->type;
    return true;
  }

  /// A connection's `qos:` value; false (reported) when it names no kind of delivery.
  bool read_qos(const YamlNode& n, std::optional<Delivery>& out) {
    if (n.kind == YamlNode::Null) return true;
    if (n.poisoned) return false;
    if (n.is_scalar())
      if (const auto d = parse_delivery(n.text)) return out = d, true;
    diag_.error(n.loc, "qos expects a kind of delivery, one of: " + delivery_names() + "; got " + shown(n));
    return false;
  }

  void read_connections() {
    std::map<std::pair<int, int>, SourceLoc> fed;  // (component, input) -> first connection
    for (const auto& rc : raw_.connections)
      if (rc.to.is_scalar()) attempted_.insert(rc.to.text);
    std::vector<NamedSchema> named;
    for (std::size_t i = 0; i < out_.components.size(); ++i)
      named.push_back({out_.components[i].name, schemas_[i]});
    for (const auto& rc : expand_patterns(raw_.connections, named, diag_)) {
      Endpoint from, to;
      const bool a = rc.from.kind != YamlNode::Null && endpoint(rc.from, true, from);
      const bool b = rc.to.kind != YamlNode::Null && endpoint(rc.to, false, to);
      std::optional<Delivery> qos;
      const bool q = read_qos(rc.qos, qos);
      if (!a || !b || !q) continue;
      if (from.type && from.type != to.type) {
        diag_.error(rc.to.loc, "type mismatch: " + rc.from.text + (from.external >= 0 ? " (external)" : "") +
                                   " carries " + from.type->name + " but " + rc.to.text + " takes " +
                                   to.type->name);
        continue;
      }
      const auto key = std::make_pair(to.component, to.port_index);
      if (auto it = fed.find(key); it != fed.end() && to.port->need != Need::Many) {
        if (duplicates_.count(cs_name(to))) continue;  // the duplicate name is the error
        diag_.error(rc.to.loc, "input " + rc.to.text + " takes one connection and is already connected at " +
                                   it->second.str());
        continue;
      }
      fed.emplace(key, rc.to.loc);
      ConnectionSpec cs;
      cs.to_component = out_.components[to.component].name;
      cs.to_port = to.port->name;
      cs.loc = rc.loc;
      cs.delivery = qos ? *qos : to.type->delivery;
      cs.delivery_given = qos.has_value();
      if (from.external >= 0) {  // provided from outside, not an edge among the graph's components
        const std::string& topic = out_.external[from.external].topic;
        cs.from_component = topic.substr(0, topic.find('.'));
        cs.from_port = topic.substr(topic.find('.') + 1);
        out_.external_connections.push_back(cs);
        continue;
      }
      cs.from_component = out_.components[from.component].name;
      cs.from_port = from.port->name;
      out_.connections.push_back(cs);
      edges_.emplace_back(from.component, to.component);
      edge_locs_.push_back(rc.loc);
    }
    fed_ = std::move(fed);
  }

  const std::string& cs_name(const Endpoint& e) const { return out_.components[e.component].name; }

  /// Whether a connection was written into `channel`, by name or by a pattern (which is an error).
  bool attempted(const std::string& channel) const {
    for (const auto& a : attempted_)
      if (a == channel || (a.find('*') != std::string::npos && glob_match(a, channel))) return true;
    return false;
  }

  void check_required_inputs() {
    for (std::size_t i = 0; i < out_.components.size(); ++i) {
      const ComponentSchema* s = schemas_[i];
      if (!s) continue;
      for (std::size_t p = 0; p < s->inputs.size(); ++p)
        if (s->inputs[p].need == Need::Required && !fed_.count({static_cast<int>(i), static_cast<int>(p)}) &&
            !attempted(out_.components[i].name + "." + s->inputs[p].name))
          diag_.error(out_.components[i].loc, "required input '" + out_.components[i].name + "." +
                                                  s->inputs[p].name + "' (" + s->inputs[p].type->name +
                                                  ") is not connected");
    }
  }

  void check_loops() {
    std::vector<bool> ft;
    for (const auto* s : schemas_) ft.push_back(s ? s->feedthrough : false);
    const ScheduleResult r = schedule(ft, edges_);
    if (r.loop.empty()) return;
    std::string path;
    for (int i : r.loop) path += (path.empty() ? "" : " -> ") + out_.components[i].name;
    SourceLoc loc = out_.components[r.loop.front()].loc;
    for (std::size_t e = 0; e < edges_.size(); ++e)
      if (edges_[e].first == r.loop[0] && edges_[e].second == r.loop[1]) loc = edge_locs_[e];
    diag_.error(
        loc, "algebraic loop: " + path +
                 "; every loop must pass through a component without direct feedthrough (such as a plant)");
  }

  const RawGraph& raw_;
  const Registry& reg_;
  const ExternalChannels* provider_;
  GraphSpec& out_;
  Diagnostics& diag_;
  std::vector<RawComponent> comps_;
  YamlNode clock_;
  std::vector<const ComponentSchema*> schemas_;
  std::vector<std::pair<int, int>> edges_;
  std::vector<SourceLoc> edge_locs_;
  std::map<std::pair<int, int>, SourceLoc> fed_;
  std::set<std::string> given_;                // parameters of the current component that the graph set
  std::set<std::string> attempted_;            // "component.input" targets of connections, valid or not
  std::map<std::string, int> external_index_;  // topic -> index in out_.external
  std::set<std::string> rejected_;             // external entries already reported as errors
  std::set<std::string> duplicates_;           // component names given twice
  std::set<std::string> reported_items_;       // for_each items already reported for a duplicate
};

}  // namespace

bool validate_graph(const RawGraph& raw, const Registry& registry, const std::vector<std::string>& overrides,
                    const ExternalChannels* provider, GraphSpec& out, Diagnostics& diag) {
  const std::size_t before = diag.size();
  Validator(raw, registry, provider, out, diag).run(overrides);
  return diag.size() == before;
}

}  // namespace cohort
