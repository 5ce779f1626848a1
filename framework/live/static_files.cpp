#include "framework/live/static_files.h"

#include <sys/stat.h>

#include <climits>
#include <cstdlib>
#include <memory>

namespace cohort::live {
namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

/// True when a segment of `path` (split at '/') is "." or "..", or the path holds a backslash.
bool has_dot_segment(const std::string& path) {
  if (path.find('\\') != std::string::npos) return true;
  std::size_t start = 0;
  while (start <= path.size()) {
    std::size_t end = path.find('/', start);
    if (end == std::string::npos) end = path.size();
    const std::string seg = path.substr(start, end - start);
    if (seg == "." || seg == "..") return true;
    start = end + 1;
  }
  return false;
}

std::string real_path(const std::string& p) {
  std::unique_ptr<char, decltype(&std::free)> r(::realpath(p.c_str(), nullptr), &std::free);
  return r ? std::string(r.get()) : std::string();
}

std::string content_type_of(const std::string& path) {
  const auto dot = path.rfind('.');
  const std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  if (ext == "html") return "text/html; charset=utf-8";
  if (ext == "js" || ext == "mjs") return "text/javascript; charset=utf-8";
  if (ext == "css") return "text/css; charset=utf-8";
  if (ext == "json" || ext == "map") return "application/json";
  if (ext == "svg") return "image/svg+xml";
  if (ext == "png") return "image/png";
  if (ext == "wasm") return "application/wasm";
  if (ext == "txt") return "text/plain; charset=utf-8";
  return "application/octet-stream";
}

}  // namespace

bool percent_decode(const std::string& in, std::string& out) {
  out.clear();
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (in[i] != '%') {
      out += in[i];
      continue;
    }
    if (i + 2 >= in.size()) return false;
    const int hi = hex_value(in[i + 1]), lo = hex_value(in[i + 2]);
    if (hi < 0 || lo < 0) return false;
    const char c = static_cast<char>(hi * 16 + lo);
    if (c == '\0') return false;
    out += c;
    i += 2;
  }
  return true;
}

StaticFile resolve_static(const std::string& root, const std::string& resource) {
  StaticFile f;
  std::string raw = resource.substr(0, resource.find_first_of("?#"));
  if (raw.empty() || raw[0] != '/') {
    f.status = 400;
    return f;
  }
  std::string path;
  if (!percent_decode(raw, path)) {
    f.status = 400;
    return f;
  }
  // Decoded twice: a "%252e%252e" that some later layer might decode again is refused too.
  std::string twice;
  if (has_dot_segment(raw) || has_dot_segment(path) ||
      (percent_decode(path, twice) && has_dot_segment(twice))) {
    f.status = 403;
    return f;
  }
  if (root.empty()) return f;
  if (path == "/") path = "/index.html";
  const std::string base = real_path(root);
  if (base.empty()) return f;
  const std::string target = real_path(base + path);
  if (target.empty()) return f;  // missing
  if (target.compare(0, base.size() + 1, base + "/") != 0) {
    f.status = 403;
    return f;
  }
  struct stat st {};
  if (::stat(target.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return f;  // directories: no listing
  f.status = 200;
  f.path = target;
  f.content_type = content_type_of(target);
  return f;
}

}  // namespace cohort::live
