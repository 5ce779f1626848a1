// Component libraries loaded at run time: named on the command line (--plugin), in a graph file
// (plugins:) or found on COHORT_PLUGIN_PATH. Each is dlopen'ed, its ABI stamp compared with this
// binary's, and its types added to the registry; from then on they are built-in types.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "framework/core/registry.h"

namespace cohort {

class PluginHost {
 public:
  explicit PluginHost(Registry& registry) : registry_(registry) {}

  /// Loads the library at `path` (one loaded already is not loaded again). Returns "" on
  /// success, else why not, naming the file: it does not load (dlerror's text), lacks the entry
  /// point or the ABI stamp, was built against another cohort, or registers a component type or
  /// a message type (by IDL name) that exists already.
  std::string load(const std::string& path);
  /// load() for a library named on the command line (--plugin), which the run's metadata then
  /// lists (a graph's `plugins:` are in its recorded text already).
  std::string load_named(const std::string& path);

  /// The file a library name stands for: a name with a '/' is a path relative to `base_dir`
  /// ("" = the working directory); a bare name is looked up in the directories of
  /// COHORT_PLUGIN_PATH, as NAME, then libNAME.so. Returns "" (with `error` set) when not found.
  static std::string resolve(const std::string& name, const std::string& base_dir, std::string& error);

  /// The libraries loaded so far, as canonical paths in load order (what `cohort launch` hands
  /// its processes as --plugin).
  const std::vector<std::string>& loaded() const { return order_; }
  /// Those of them loaded by load_named().
  const std::vector<std::string>& named() const { return named_; }

 private:
  std::string check_and_add(void* handle, const std::string& path);
  Registry& registry_;
  std::set<std::string> loaded_;  ///< canonical paths
  std::vector<std::string> order_;
  std::vector<std::string> named_;
};

/// The `--plugin PATH` values of a command line (`--plugin P` and `--plugin=P`), in order. They
/// are loaded before the command line is parsed, because each command reads the registry then.
std::vector<std::string> plugin_arguments(int argc, char** argv);

/// Adds the entry "plugins" (the named() libraries, one a line) to a run's metadata entries when
/// there are any; a run without them records what it always did.
void add_plugin_metadata(std::map<std::string, std::string>& entries);

/// Loads the libraries a run's metadata lists under "plugins"; returns "" or the first error.
std::string load_recorded_plugins(const std::map<std::string, std::string>& entries);

/// The host the graph loader reaches for a graph's `plugins:` list (set once by main; nullptr in
/// programs that load no libraries, where such a graph is an error).
PluginHost* plugin_host();
void set_plugin_host(PluginHost* host);

}  // namespace cohort
