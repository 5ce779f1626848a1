#include "framework/graph/connection_patterns.h"

namespace cohort {

bool glob_match(const std::string& glob, const std::string& name) {
  // Iterative matching with one backtrack point: the last '*' seen.
  std::size_t g = 0, n = 0, star = std::string::npos, mark = 0;
  while (n < name.size()) {
    if (g < glob.size() && glob[g] == '*') {
      star = g++;
      mark = n;
    } else if (g < glob.size() && glob[g] == name[n]) {
      ++g, ++n;
    } else if (star != std::string::npos) {
      g = star + 1;
      n = ++mark;
    } else {
      return false;
    }
  }
  while (g < glob.size() && glob[g] == '*') ++g;
  return g == glob.size();
}

namespace {

bool has_port(const ComponentSchema& s, const std::string& port) {
  for (const auto& p : s.outputs)
    if (p.name == port) return true;
  return false;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

/// The channels `comp_glob.port` names, in component order; reports when there are none.
std::vector<std::string> matches_of(const YamlNode& from, const std::vector<NamedSchema>& components,
                                    Diagnostics& diag) {
  const std::string& text = from.text;
  const std::size_t dot = text.find('.');
  const std::string glob = text.substr(0, dot), port = text.substr(dot + 1);
  std::vector<std::string> found, without_port;
  for (const auto& c : components) {
    if (!c.schema || !glob_match(glob, c.name)) continue;
    if (has_port(*c.schema, port))
      found.push_back(c.name + "." + port);
    else
      without_port.push_back(c.name);
  }
  if (found.empty())
    diag.error(from.loc, "the pattern '" + text + "' matches no output of the graph's components" +
                             (without_port.empty() ? " (no component is named like '" + glob + "')"
                                                   : " (named like it, without an output '" + port +
                                                         "': " + joined(without_port) + ")"));
  return found;
}

/// The entries of `except` (one channel or a list of them), each checked against the matches.
bool read_except(const RawConnection& rc, const std::vector<std::string>& found,
                 std::vector<std::string>& out, Diagnostics& diag) {
  if (rc.except.kind == YamlNode::Null) return true;
  std::vector<const YamlNode*> entries;
  if (rc.except.is_seq())
    for (const auto& e : rc.except.items) entries.push_back(&e);
  else
    entries.push_back(&rc.except);
  bool ok = true;
  for (const YamlNode* e : entries) {
    if (e->poisoned) return false;
    bool among = false;
    for (const auto& f : found) among = among || (e->is_scalar() && e->text == f);
    if (!among) {
      diag.error(
          e->loc,
          "'except' leaves out channels that '" + rc.from.text + "' matches (" + joined(found) + "); " +
              (e->is_scalar() ? "'" + e->text + "' is not one" : "got " + std::string(e->kind_name())));
      ok = false;
    }
    if (e->is_scalar()) out.push_back(e->text);
  }
  return ok;
}

bool is_pattern(const YamlNode& n) {
  return n.is_scalar() && !n.poisoned && n.text.find('*') != std::string::npos;
}

}  // namespace

std::vector<RawConnection> expand_patterns(const std::vector<RawConnection>& connections,
                                           const std::vector<NamedSchema>& components, Diagnostics& diag) {
  std::vector<RawConnection> out;
  for (const auto& rc : connections) {
    if (is_pattern(rc.to)) {
      diag.error(rc.to.loc, "'" + rc.to.text + "': a pattern ('*') may only be a connection's 'from'");
      continue;
    }
    if (!is_pattern(rc.from)) {
      if (rc.except.kind != YamlNode::Null) {
        diag.error(rc.except.loc,
                   "'except' leaves channels out of a pattern 'from' such as vision_*.observation; "
                   "this 'from' has no '*'");
        continue;
      }
      out.push_back(rc);
      continue;
    }
    const std::size_t dot = rc.from.text.find('.');
    if (dot == std::string::npos || dot == 0 || rc.from.text.find('*', dot) != std::string::npos) {
      diag.error(rc.from.loc,
                 "a pattern 'from' is component_glob.output with '*' in the component name only, "
                 "like vision_*.observation; got '" +
                     rc.from.text + "'");
      continue;
    }
    const std::vector<std::string> found = matches_of(rc.from, components, diag);
    if (found.empty()) continue;
    std::vector<std::string> left_out;
    if (!read_except(rc, found, left_out, diag)) continue;
    for (const auto& channel : found) {
      bool skip = false;
      for (const auto& e : left_out) skip = skip || e == channel;
      if (skip) continue;
      RawConnection one = rc;
      one.from.text = channel;
      one.except = YamlNode{};
      out.push_back(std::move(one));
    }
  }
  return out;
}

}  // namespace cohort
