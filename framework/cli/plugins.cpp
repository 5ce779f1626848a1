#include "framework/cli/plugins.h"

#include <dlfcn.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "framework/cli/version.h"
#include "framework/core/plugin.h"

namespace cohort {

namespace {
namespace fs = std::filesystem;

PluginHost* g_host = nullptr;

std::vector<std::string> search_path() {
  std::vector<std::string> dirs;
  const char* env = std::getenv("COHORT_PLUGIN_PATH");
  if (!env) return dirs;
  std::stringstream ss(env);
  std::string dir;
  while (std::getline(ss, dir, ':'))
    if (!dir.empty()) dirs.push_back(dir);
  return dirs;
}

// A message type of `added` whose IDL name `existing` has for another C++ type.
std::string clashing_message(const Registry& existing, const Registry& added) {
  const auto known = existing.message_types();
  for (const auto& [name, type] : added.message_types()) {
    auto it = known.find(name);
    if (it != known.end() && it->second != type) return name;
  }
  return "";
}
}  // namespace

std::string PluginHost::resolve(const std::string& name, const std::string& base_dir, std::string& error) {
  if (name.find('/') != std::string::npos) {
    const fs::path p = base_dir.empty() || fs::path(name).is_absolute()
                           ? fs::path(name)
                           : (fs::path(base_dir) / name).lexically_normal();
    if (fs::exists(p)) return p.string();
    error = p.string() + ": no such component library";
    return "";
  }
  const std::vector<std::string> dirs = search_path();
  for (const std::string& dir : dirs)
    for (const std::string& file : {name, "lib" + name + ".so"})
      if (fs::exists(fs::path(dir) / file)) return (fs::path(dir) / file).string();
  error = "component library '" + name + "' not found in COHORT_PLUGIN_PATH (" +
          (dirs.empty() ? std::string("unset") : std::string(std::getenv("COHORT_PLUGIN_PATH"))) +
          "); a path needs a '/' (./" + name + ")";
  return "";
}

std::string PluginHost::load(const std::string& path) {
  std::error_code ec;
  const fs::path canon = fs::canonical(path, ec);
  if (ec) return path + ": cannot load component library: " + ec.message();
  if (loaded_.count(canon.string())) return "";
  // RTLD_NOW: a missing symbol is an error here, not in the middle of a run. RTLD_LOCAL: two
  // libraries' own symbols do not bind to each other; the framework's come from this binary.
  void* handle = dlopen(canon.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) return path + ": cannot load component library: " + dlerror();
  std::string error = check_and_add(handle, path);
  if (!error.empty()) {
    dlclose(handle);
    return error;
  }
  // Never closed: its code runs until the process ends.
  loaded_.insert(canon.string());
  order_.push_back(canon.string());
  return "";
}

std::string PluginHost::load_named(const std::string& path) {
  const std::size_t before = order_.size();
  std::string error = load(path);
  if (error.empty() && order_.size() > before) named_.push_back(order_.back());
  return error;
}

std::string PluginHost::check_and_add(void* handle, const std::string& path) {
  const auto* stamp = static_cast<const char*>(dlsym(handle, kPluginAbiSymbol));
  void* entry = dlsym(handle, kPluginEntrySymbol);
  if (!entry || !stamp)
    return path + ": not a cohort component library: it does not define " +
           (entry ? kPluginAbiSymbol : kPluginEntrySymbol) +
           " (build it with cohort_add_component_library and define cohort_plugin_register)";
  if (std::strcmp(stamp, kAbiStamp) != 0)
    return path + ": built against another cohort (" + stamp + "); this binary is " + kAbiStamp +
           ": rebuild the library against this installation";
  Registry added;
  try {
    reinterpret_cast<void (*)(Registry&)>(entry)(added);
  } catch (const std::exception& e) {
    return path + ": registering its components failed: " + e.what();
  }
  const std::string clash = clashing_message(registry_, added);
  if (!clash.empty())
    return path + ": message type '" + clash + "' exists already (another C++ type has this IDL name)";
  try {
    registry_.absorb(std::move(added));
  } catch (const std::logic_error& e) {
    return path + ": " + e.what();
  }
  return "";
}

std::vector<std::string> plugin_arguments(int argc, char** argv) {
  std::vector<std::string> out;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--") break;
    if (a == "--plugin" && i + 1 < argc)
      out.push_back(argv[++i]);
    else if (a.rfind("--plugin=", 0) == 0)
      out.push_back(a.substr(9));
  }
  return out;
}

void add_plugin_metadata(std::map<std::string, std::string>& entries) {
  if (!g_host || g_host->named().empty()) return;
  std::string lines;
  for (const std::string& p : g_host->named()) lines += p + "\n";
  entries["plugins"] = lines;
}

std::string load_recorded_plugins(const std::map<std::string, std::string>& entries) {
  auto it = entries.find("plugins");
  if (it == entries.end()) return "";
  if (!g_host) return "the recording names component libraries, which this program does not load";
  std::stringstream ss(it->second);
  std::string path;
  while (std::getline(ss, path))
    if (!path.empty()) {
      std::string error = g_host->load(path);
      if (!error.empty()) return error;
    }
  return "";
}

PluginHost* plugin_host() {
  return g_host;
}
void set_plugin_host(PluginHost* host) {
  g_host = host;
}

}  // namespace cohort
