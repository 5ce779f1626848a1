// JsonWriter: writes JSON text into a string, value by value, putting the commas between members
// and elements itself. The live server's messages (protocol.h) and the live graph (graph_json.h)
// are written with it.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace cohort::live {

class JsonWriter {
 public:
  /// Appends to `out`, which must outlive the writer.
  explicit JsonWriter(std::string& out) : out_(out) {}

  JsonWriter& begin_object() { return open('{'); }
  JsonWriter& end_object() { return close('}'); }
  JsonWriter& begin_array() { return open('['); }
  JsonWriter& end_array() { return close(']'); }
  /// A member's name, inside an object; its value comes next.
  JsonWriter& key(std::string_view name);

  JsonWriter& string(std::string_view s);
  /// The shortest text that reads back the same; a non-finite number as null.
  JsonWriter& number(double v);
  JsonWriter& integer(std::int64_t v);
  JsonWriter& unsigned_integer(std::uint64_t v);
  JsonWriter& boolean(bool v);
  JsonWriter& null();
  /// A value that is JSON text already (a parameter table, a nested document).
  JsonWriter& raw(std::string_view json);

 private:
  void before_value();  // the comma before an element or a member, unless it is the first
  JsonWriter& open(char bracket);
  JsonWriter& close(char bracket);
  std::string& out_;
  bool first_ = true;  // nothing written yet in the innermost object or array (or after a key)
};

}  // namespace cohort::live
