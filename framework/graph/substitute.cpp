#include "framework/graph/substitute.h"

#include <cctype>

namespace cohort {

std::string names_of(const Env& env) {
  if (env.empty()) return "(none)";
  std::string s;
  for (const auto& [k, v] : env) s += (s.empty() ? "" : ", ") + k;
  return s;
}

namespace {

bool name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

std::string keys_of(const YamlNode& map) {
  std::string s;
  for (const auto& [k, v] : map.entries) s += (s.empty() ? "" : ", ") + k.text;
  return s.empty() ? "(none)" : s;
}

/// One `[i]` step of a reference; nullptr (with the reason in why) when it does not apply.
const YamlNode* item_of(const YamlNode& n, const std::string& so_far, const std::string& index,
                        std::string& why) {
  if (!n.is_seq()) {
    why = "'" + so_far + "' is " + n.kind_name() + ", so '[" + index + "]' has no list to index";
    return nullptr;
  }
  if (index.empty() || index.size() > 9 || index.find_first_not_of("0123456789") != std::string::npos) {
    why = "'[" + index + "]' after '" + so_far + "' must be an item number from 0";
    return nullptr;
  }
  const std::size_t i = std::stoul(index);
  if (i >= n.items.size()) {
    why = "'" + so_far + "' has " + std::to_string(n.items.size()) + " items, so '[" + index +
          "]' is past its end";
    return nullptr;
  }
  return &n.items[i];
}

/// One `.key` step of a reference.
const YamlNode* value_of(const YamlNode& n, const std::string& so_far, const std::string& key,
                         std::string& why) {
  if (!n.is_map()) {
    why = "'" + so_far + "' is " + n.kind_name() + ", so '." + key + "' has no mapping to look in";
    return nullptr;
  }
  if (const YamlNode* v = n.get(key)) return v;
  why = "'" + so_far + "' has no key '" + key + "'; its keys: " + keys_of(n);
  return nullptr;
}

/// The node a reference such as `r[0]` or `p.id` names; nullptr with the reason in why.
const YamlNode* resolve(const std::string& ref, const Env& env, std::string& why) {
  std::size_t i = 0;
  while (i < ref.size() && name_char(ref[i])) ++i;
  const std::string name = ref.substr(0, i);
  auto it = env.find(name);
  if (name.empty() || it == env.end()) {
    why = "unknown argument '${" + ref + "}'; arguments here: " + names_of(env);
    return nullptr;
  }
  const YamlNode* n = &it->second;
  while (n && i < ref.size()) {
    const std::string so_far = ref.substr(0, i);
    if (ref[i] == '[') {
      const std::size_t close = ref.find(']', i);
      if (close == std::string::npos) {
        why = "'[' without ']' in '${" + ref + "}'";
        return nullptr;
      }
      n = item_of(*n, so_far, ref.substr(i + 1, close - i - 1), why);
      i = close + 1;
    } else if (ref[i] == '.') {
      std::size_t j = i + 1;
      while (j < ref.size() && name_char(ref[j])) ++j;
      n = value_of(*n, so_far, ref.substr(i + 1, j - i - 1), why);
      i = j;
    } else {
      why = "'${" + ref + "}' is not a reference: a name, then [item] or .key";
      return nullptr;
    }
  }
  return n;
}

YamlNode poisoned(const YamlNode& n) {
  YamlNode bad = n;
  bad.poisoned = true;
  return bad;
}

YamlNode substitute_scalar(const YamlNode& n, const Env& env, Diagnostics& diag) {
  const std::string& t = n.text;
  std::string why;
  if (t.size() > 3 && t.compare(0, 2, "${") == 0 && t.back() == '}' && t.find("${", 2) == std::string::npos) {
    const YamlNode* v = resolve(t.substr(2, t.size() - 3), env, why);
    if (v) return *v;
    diag.error(n.loc, why);
    return poisoned(n);
  }
  YamlNode out = n;
  out.text.clear();
  std::size_t i = 0;
  while (i < t.size()) {
    const std::size_t open = t.find("${", i);
    if (open == std::string::npos) {
      out.text += t.substr(i);
      break;
    }
    out.text += t.substr(i, open - i);
    const std::size_t close = t.find('}', open);
    if (close == std::string::npos) {
      diag.error(n.loc, "unterminated '${' in '" + t + "'");
      return poisoned(n);
    }
    const std::string ref = t.substr(open + 2, close - open - 2);
    const YamlNode* v = resolve(ref, env, why);
    if (!v) {
      diag.error(n.loc, why);
      out.poisoned = true;
    } else if (!v->is_scalar()) {
      diag.error(n.loc, "argument '" + ref + "' is " + v->kind_name() + " and cannot be part of text");
      out.poisoned = true;
    } else {
      out.text += v->text;
    }
    i = close + 1;
  }
  return out;
}

}  // namespace

YamlNode substitute(const YamlNode& n, const Env& env, Diagnostics& diag) {
  if (n.kind == YamlNode::Seq) {
    YamlNode out = n;
    out.items.clear();
    for (const auto& item : n.items) out.items.push_back(substitute(item, env, diag));
    return out;
  }
  if (n.kind == YamlNode::Map) {
    YamlNode out = n;
    out.entries.clear();
    for (const auto& [k, v] : n.entries) out.entries.emplace_back(k, substitute(v, env, diag));
    return out;
  }
  if (n.kind != YamlNode::Scalar || n.text.find("${") == std::string::npos) return n;
  return substitute_scalar(n, env, diag);
}

}  // namespace cohort
