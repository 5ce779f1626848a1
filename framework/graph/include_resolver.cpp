// Reading graph files: includes (once, or repeated over a list) with argument substitution,
// structure checks.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>

#include "framework/graph/raw_graph.h"
#include "framework/graph/substitute.h"

namespace cohort {
namespace {

namespace fs = std::filesystem;

class Reader {
 public:
  Reader(RawGraph& out, Diagnostics& diag) : out_(out), diag_(diag) {}

  void read(const std::string& path, const std::string* text, const Env& with, const SourceLoc& from,
            bool top) {
    std::error_code ec;
    const fs::path canon = fs::weakly_canonical(fs::path(path), ec);
    const std::string key = ec ? path : canon.string();
    if (stack_.count(key)) {
      diag_.error(from, "include cycle: '" + path + "' includes itself");
      return;
    }
    if (!within_limits(path, from)) return;
    YamlNode root;
    std::string file_text;
    if (text) {
      file_text = *text;
      if (!parse_yaml(file_text, path, root, diag_)) return;
    } else if (!parse_yaml_file(path, from, root, &file_text, diag_)) {
      return;
    }
    if (std::find(out_.files.begin(), out_.files.end(), path) == out_.files.end()) out_.files.push_back(path);
    if (top) out_.source_text = file_text;
    if (root.kind == YamlNode::Null) {
      diag_.error({path, 1, 1}, "the graph file is empty; expected a mapping with 'components'");
      return;
    }
    if (!root.is_map()) {
      diag_.error(root.loc,
                  std::string("a graph file must be a mapping of clock, components, connections; found ") +
                      root.kind_name());
      return;
    }
    stack_.insert(key);
    static const std::set<std::string> known = {"clock",       "args",        "include",  "components",
                                                "connections", "description", "external", "plugins"};
    for (const auto& [k, v] : root.entries)
      if (!known.count(k.text))
        diag_.error(k.loc, "unknown key '" + k.text +
                               "'; expected one of: clock, args, include, components, connections, external, "
                               "plugins, description");

    const std::size_t errors_before = diag_.size();
    const Env env = bind_args(root, with, from, top, path);
    if (diag_.size() != errors_before) {  // its contents would only repeat the argument errors
      stack_.erase(key);
      return;
    }
    if (const YamlNode* clock = root.get("clock")) {
      if (top)
        out_.clock = *clock;
      else
        diag_.error(clock->loc, "'clock' may only be set in the top-level graph file");
    }
    if (const YamlNode* plugins = root.get("plugins")) {
      if (top)
        out_.plugins = *plugins;
      else
        diag_.error(plugins->loc, "'plugins' may only be set in the top-level graph file");
    }
    for (const auto& [k, v] : root.entries)
      if (k.text == "external") {
        if (top) {
          out_.external = v;
          out_.external_key = k.loc;
        } else {
          diag_.error(k.loc, "'external' may only be set in the top-level graph file");
        }
      }
    if (const YamlNode* inc = root.get("include")) read_includes(*inc, env, path);
    if (const YamlNode* comps = root.get("components")) read_components(substitute(*comps, env, diag_));
    if (const YamlNode* conns = root.get("connections")) read_connections(substitute(*conns, env, diag_));
    stack_.erase(key);
  }

 private:
  Env bind_args(const YamlNode& root, const Env& with, const SourceLoc& from, bool top,
                const std::string& path) {
    const YamlNode* args = root.get("args");
    if (!args) return with;
    if (!args->is_map()) {
      diag_.error(args->loc, "'args' must be a mapping of argument names to defaults (null = required)");
      return with;
    }
    Env env;
    const std::size_t errors_before = diag_.size();
    for (const auto& [k, def] : args->entries) {
      auto it = with.find(k.text);
      if (it != with.end())
        env[k.text] = it->second;
      else if (def.kind != YamlNode::Null)
        env[k.text] = default_value(def, env, errors_before);
      else if (!top)
        diag_.error(from, "including '" + path + "' needs argument '" + k.text + "'");
      else
        diag_.error(k.loc, "argument '" + k.text + "' has no default and nothing sets it");
    }
    for (const auto& [name, v] : with)
      if (!args->get(name)) {
        std::string known;
        for (const auto& [k, d] : args->entries) known += (known.empty() ? "" : ", ") + k.text;
        diag_.error(v.loc, "'" + path + "' takes no argument '" + name + "'; it takes: " + known);
      }
    return env;
  }

  /// An argument's default, which may use the arguments before it; when one of those is
  /// missing (already reported since errors_before), what that breaks here is not repeated.
  YamlNode default_value(const YamlNode& def, const Env& env, std::size_t errors_before) {
    Diagnostics local;
    YamlNode v = substitute(def, env, local);
    if (diag_.size() == errors_before)
      for (const Diagnostic& d : local.items()) diag_.error(d.loc, d.message);
    return v;
  }

  void read_includes(const YamlNode& inc, const Env& env, const std::string& path) {
    if (!inc.is_seq()) {
      diag_.error(inc.loc, "'include' must be a list of {file: ..., with: {...}}");
      return;
    }
    for (const auto& item : inc.items) {
      if (item.is_map() && (item.get("for_each") || item.get("as")))
        read_repeated_include(item, env, path);
      else
        read_include(substitute(item, env, diag_), path);
    }
  }

  /// `{file, for_each: LIST, as: NAME, with}`: the include once per item of LIST, in its order,
  /// with `${NAME}` (and `${NAME[i]}`, `${NAME.key}`) standing for the item in `file` and `with`.
  void read_repeated_include(const YamlNode& item, const Env& env, const std::string& path) {
    const YamlNode* each = item.get("for_each");
    const YamlNode* as = item.get("as");
    if (!each) {
      diag_.error(as->loc, "'as' names the item of a 'for_each' list; this include has no 'for_each'");
      return;
    }
    const std::size_t errors_before = diag_.size();
    const YamlNode list = substitute(*each, env, diag_);
    if (diag_.size() != errors_before) return;
    if (!list.is_seq()) {
      diag_.error(each->loc, std::string("'for_each' repeats the include over a list, like ${robots}; got ") +
                                 list.kind_name() + (list.is_scalar() ? " '" + list.text + "'" : "") +
                                 (list.loc.line > 0 && list.loc.str() != each->loc.str()
                                      ? " (written at " + list.loc.str() + ")"
                                      : ""));
      return;
    }
    if (!as || !as->is_scalar() || !valid_repeat_name(as->text)) {
      diag_.error(as ? as->loc : each->loc,
                  "'for_each' needs 'as: NAME', the name (letters, digits, '_') its item takes in 'file' "
                  "and 'with' as ${NAME}");
      return;
    }
    if (env.count(as->text)) {
      diag_.error(as->loc, "'as: " + as->text + "' would hide the argument '" + as->text +
                               "' of this file; choose another name");
      return;
    }
    YamlNode body = item;
    body.entries.clear();
    for (const auto& [k, v] : item.entries)
      if (k.text != "for_each" && k.text != "as") body.entries.emplace_back(k, v);
    for (const YamlNode& element : list.items) {
      Env with_item = env;
      with_item[as->text] = element;
      const std::size_t before = diag_.size();
      const YamlNode one = substitute(body, with_item, diag_);
      if (diag_.size() != before) return;  // the next items would repeat the same errors
      repeats_.push_back(element.loc);
      read_include(one, path);
      repeats_.pop_back();
    }
  }

  /// Whether one more file may be read at `from`; false, reported once, past kMaxIncludeDepth
  /// or kMaxIncludeReads.
  bool within_limits(const std::string& path, const SourceLoc& from) {
    if (stack_.size() >= kMaxIncludeDepth) {
      diag_.error(from, "including '" + path + "' here nests includes " +
                            std::to_string(kMaxIncludeDepth + 1) + " files deep; at most " +
                            std::to_string(kMaxIncludeDepth) + " are allowed");
      return false;
    }
    if (++reads_ > kMaxIncludeReads) {
      if (reads_ == kMaxIncludeReads + 1)
        diag_.error(from, "including '" + path + "' here reads a graph file for the " +
                              std::to_string(kMaxIncludeReads + 1) +
                              "th time (includes and repeats counted); at most " +
                              std::to_string(kMaxIncludeReads) + " are allowed");
      return false;
    }
    return true;
  }

  static bool valid_repeat_name(const std::string& s) {
    if (s.empty()) return false;
    for (char c : s)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
    return true;
  }

  /// One include, its arguments already substituted.
  void read_include(const YamlNode& item, const std::string& path) {
    const YamlNode* file = item.is_map() ? item.get("file") : (item.is_scalar() ? &item : nullptr);
    if (!file || !file->is_scalar()) {
      diag_.error(item.loc, "an include needs 'file: path/to/graph.yaml'");
      return;
    }
    Env with;
    if (item.is_map()) {
      for (const auto& [k, v] : item.entries)
        if (k.text != "file" && k.text != "with" && k.text != "for_each" && k.text != "as")
          diag_.error(k.loc, "unknown key '" + k.text + "' in include; expected file, with, for_each, as");
      if (const YamlNode* w = item.get("with")) {
        if (!w->is_map())
          diag_.error(w->loc, "'with' must be a mapping of argument values");
        else
          for (const auto& [k, v] : w->entries) with[k.text] = v;
      }
    }
    const fs::path target = fs::path(path).parent_path() / file->text;
    read(target.lexically_normal().string(), nullptr, with, file->loc, false);
  }

  void read_components(const YamlNode& comps) {
    if (!comps.is_seq()) {
      diag_.error(comps.loc, "'components' must be a list of {name, type, rate, params}");
      return;
    }
    for (const auto& c : comps.items) {
      if (!c.is_map()) {
        diag_.error(c.loc,
                    std::string("a component must be a mapping with name and type; found ") + c.kind_name());
        continue;
      }
      RawComponent rc;
      rc.loc = c.loc;
      if (!repeats_.empty()) rc.repeat_item = repeats_.back();
      for (const auto& [k, v] : c.entries) {
        if (k.text == "name")
          rc.name = v;
        else if (k.text == "type")
          rc.type = v;
        else if (k.text == "rate")
          rc.rate = v;
        else if (k.text == "process")
          rc.process = v;
        else if (k.text == "params") {
          if (v.kind == YamlNode::Null) continue;
          if (!v.is_map())
            diag_.error(v.loc, "'params' must be a mapping of parameter names to values");
          else
            rc.params = v.entries;
        } else {
          diag_.error(
              k.loc, "unknown key '" + k.text + "' in component; expected name, type, rate, params, process");
        }
      }
      if (rc.name.kind == YamlNode::Null) diag_.error(c.loc, "component without 'name'");
      if (rc.type.kind == YamlNode::Null) diag_.error(c.loc, "component without 'type'");
      out_.components.push_back(std::move(rc));
    }
  }

  void read_connections(const YamlNode& conns) {
    if (!conns.is_seq()) {
      diag_.error(conns.loc, "'connections' must be a list of {from: a.port, to: b.port}");
      return;
    }
    for (const auto& c : conns.items) {
      if (!c.is_map()) {
        diag_.error(c.loc, "a connection must be {from: component.output, to: component.input}");
        continue;
      }
      RawConnection rc;
      rc.loc = c.loc;
      for (const auto& [k, v] : c.entries) {
        if (k.text == "from")
          rc.from = v;
        else if (k.text == "to")
          rc.to = v;
        else if (k.text == "qos")
          rc.qos = v;
        else if (k.text == "except")
          rc.except = v;
        else
          diag_.error(k.loc, "unknown key '" + k.text + "' in connection; expected from, to, qos, except");
      }
      if (rc.from.kind == YamlNode::Null) diag_.error(c.loc, "connection without 'from: component.output'");
      if (rc.to.kind == YamlNode::Null) diag_.error(c.loc, "connection without 'to: component.input'");
      out_.connections.push_back(std::move(rc));
    }
  }

  RawGraph& out_;
  Diagnostics& diag_;
  std::set<std::string> stack_;
  std::size_t reads_ = 0;           // files read so far, for kMaxIncludeReads
  std::vector<SourceLoc> repeats_;  // the for_each items of the includes being read, innermost last
};

}  // namespace

bool read_raw_graph(const std::string& path, const std::string* text, RawGraph& out, Diagnostics& diag) {
  const std::size_t before = diag.size();
  out.file = path;
  Reader(out, diag).read(path, text, {}, SourceLoc{path, 0, 0}, true);
  return diag.size() == before;
}

}  // namespace cohort
