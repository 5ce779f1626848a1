#include "framework/graph/yaml_tree.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

namespace cohort {

const YamlNode* YamlNode::get(const std::string& key) const {
  for (const auto& [k, v] : entries)
    if (k.text == key) return &v;
  return nullptr;
}

const char* YamlNode::kind_name() const {
  switch (kind) {
    case Null: return "nothing";
    case Scalar: return "a scalar";
    case Seq: return "a list";
    case Map: return "a mapping";
  }
  return "?";
}

namespace {
SourceLoc at(const std::string& file, const YAML::Mark& m) {
  if (m.line < 0) return {file, 0, 0};
  return {file, m.line + 1, m.column + 1};
}

/// Converts one document, counting its nodes against kMaxYamlNodes.
class Converter {
 public:
  Converter(const std::string& file, Diagnostics& diag) : file_(file), diag_(diag) {}
  void convert(const YAML::Node& n, YamlNode& out);

 private:
  const std::string& file_;
  Diagnostics& diag_;
  std::size_t nodes_ = 0;
  bool over_ = false;
};

void Converter::convert(const YAML::Node& n, YamlNode& out) {
  out.loc = at(file_, n.Mark());
  if (over_) return;
  if (++nodes_ > kMaxYamlNodes) {
    over_ = true;
    diag_.error(out.loc,
                "the document grows past " + std::to_string(kMaxYamlNodes) +
                    " nodes here (aliases expanded: an alias repeating aliases?); a graph file is smaller");
    return;
  }
  switch (n.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null: out.kind = YamlNode::Null; break;
    case YAML::NodeType::Scalar:
      out.kind = YamlNode::Scalar;
      out.text = n.Scalar();
      out.plain = n.Tag() != "!";
      break;
    case YAML::NodeType::Sequence:
      out.kind = YamlNode::Seq;
      for (const auto& item : n) {
        out.items.emplace_back();
        convert(item, out.items.back());
      }
      break;
    case YAML::NodeType::Map:
      out.kind = YamlNode::Map;
      for (const auto& kv : n) {
        YamlNode k, v;
        convert(kv.first, k);
        convert(kv.second, v);
        if (over_) return;
        if (!k.is_scalar()) {
          diag_.error(k.loc, "a mapping key must be a plain name");
          continue;
        }
        if (const YamlNode* prev = out.get(k.text)) {
          diag_.error(k.loc, "duplicate key '" + k.text + "' (first at " + prev->loc.str() + ")");
          continue;
        }
        out.entries.emplace_back(std::move(k), std::move(v));
      }
      break;
  }
}
}  // namespace

bool parse_yaml(const std::string& text, const std::string& file, YamlNode& out, Diagnostics& diag) {
  if (text.size() > kMaxGraphFileBytes) {
    diag.error({file, 1, 1}, "the file holds " + std::to_string(text.size()) +
                                 " bytes; a graph file is at most " + std::to_string(kMaxGraphFileBytes));
    return false;
  }
  try {
    const YAML::Node root = YAML::Load(text);
    const std::size_t before = diag.size();
    Converter(file, diag).convert(root, out);
    return diag.size() == before;
  } catch (const YAML::Exception& e) {
    diag.error(at(file, e.mark), "invalid YAML: " + e.msg);
    return false;
  }
}

bool parse_yaml_file(const std::string& path, const SourceLoc& from, YamlNode& out, std::string* text,
                     Diagnostics& diag) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diag.error(from, "cannot read graph file '" + path + "'");
    return false;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  if (text) *text = ss.str();
  return parse_yaml(ss.str(), path, out, diag);
}

}  // namespace cohort
