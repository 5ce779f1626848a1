// A small JSON reader for what clients of the live server send (text frames of a few hundred
// bytes): objects, arrays, strings, numbers, true, false, null. Strict (RFC 8259), with a depth
// limit so a hostile frame cannot exhaust the stack.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace cohort::live {

/// One parsed JSON value.
struct JsonValue {
  enum class Kind { Null, Bool, Number, String, Array, Object };
  Kind kind = Kind::Null;
  bool boolean = false;
  double number = 0;
  std::string text;                                       ///< Kind::String (UTF-8, escapes resolved)
  std::vector<JsonValue> items;                           ///< Kind::Array
  std::vector<std::pair<std::string, JsonValue>> fields;  ///< Kind::Object, in document order

  /// The member `key` of an object, or nullptr (also when this is not an object).
  const JsonValue* get(std::string_view key) const;
  bool is_number() const { return kind == Kind::Number; }
  bool is_string() const { return kind == Kind::String; }
  bool is_array() const { return kind == Kind::Array; }
  bool is_object() const { return kind == Kind::Object; }
};

/// Nesting deeper than this is refused.
constexpr int kMaxJsonDepth = 32;

/// Parses the whole of `text` into `out`. Returns false with a short reason in `error` (a
/// position and what was expected) when it is not one valid JSON value.
bool parse_json(std::string_view text, JsonValue& out, std::string& error);

}  // namespace cohort::live
