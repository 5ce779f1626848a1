// Registry: component type names to factories, and the schema each type declares.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "framework/core/component.h"

namespace cohort {

/// A constructed component together with what it declared.
struct Instance {
  std::unique_ptr<Component> component;
  ComponentSchema schema;
  std::vector<ParamProblem> problems;  ///< parameter problems the component found itself
};

class Registry {
 public:
  using Factory = std::function<std::unique_ptr<Component>(Builder&)>;

  /// Registers T, which must be constructible from Builder&. `doc` is a one-line summary. Reads
  /// the type's schema by constructing it with default parameters; throws std::logic_error,
  /// naming the type, when the type is registered already, declares a name twice
  /// (require_unique_names) or misdeclares a parameter.
  template <class T>
  void add(const std::string& type, const std::string& doc) {
    add(type, doc, [](Builder& b) { return std::make_unique<T>(b); });
  }
  void add(const std::string& type, const std::string& doc, Factory f);

  bool has(const std::string& type) const { return entries_.count(type) != 0; }
  /// Type names, sorted.
  std::vector<std::string> types() const;
  /// The schema of a type, as read when it was registered.
  const ComponentSchema& schema(const std::string& type) const;
  /// Every message type some registered component reads or writes, by IDL name: what a graph's
  /// external channels, `cohort export` and `cohort metrics` can decode.
  std::map<std::string, const MsgType*> message_types() const;
  /// Moves every type of `other` into this registry (a component library's types, registered
  /// apart first so that they can be checked); throws std::logic_error naming the first type that
  /// exists here already, and then moves nothing.
  void absorb(Registry&& other);
  /// Constructs a component with validated parameter values.
  Instance make(const std::string& type, const ParamValues& values) const;

 private:
  struct Entry {
    std::string doc;
    Factory factory;
    ComponentSchema schema;
  };
  std::map<std::string, Entry> entries_;
};

}  // namespace cohort
