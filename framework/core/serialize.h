// Encodings derived from a message's field list: CDR (XCDR1, little endian, with the 4-byte
// encapsulation header), OMG IDL text, JSON and flattened CSV columns.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "framework/core/msg.h"

namespace cohort {

// ---------------------------------------------------------------------------------------------
// CDR
// ---------------------------------------------------------------------------------------------

namespace detail {

/// Counts the bytes of an encoding: the first pass of encode_cdr.
struct CdrCounter {
  std::size_t pos = 0;  ///< bytes so far, after the encapsulation header
  void bytes(const void*, std::size_t n) { pos += n; }
  void pad(std::size_t n) { pos += n; }
};

/// Copies an encoding into a buffer sized by CdrCounter whose padding is already zero.
struct CdrFiller {
  std::uint8_t* base;   ///< the first byte after the encapsulation header
  std::size_t pos = 0;  ///< bytes so far
  void bytes(const void* p, std::size_t n) {
    std::memcpy(base + pos, p, n);
    pos += n;
  }
  void pad(std::size_t n) { pos += n; }
};

/// Walks v in XCDR1 order (little endian; alignment relative to the end of the encapsulation
/// header), handing each primitive's bytes and each padding run to `out`.
template <class Out, class T>
void cdr_walk(Out& out, const T& v) {
  if constexpr (std::is_enum_v<T>) {
    cdr_walk(out, static_cast<std::underlying_type_t<T>>(v));
  } else if constexpr (std::is_same_v<T, bool>) {
    const std::uint8_t b = v ? 1 : 0;
    out.bytes(&b, 1);
  } else if constexpr (std::is_arithmetic_v<T>) {
    out.pad((sizeof(T) - out.pos % sizeof(T)) % sizeof(T));
    out.bytes(&v, sizeof(T));
  } else if constexpr (detail::is_std_array<T>::value) {
    using E = std::decay_t<decltype(v[0])>;
    if constexpr (std::is_arithmetic_v<E> && !std::is_same_v<E, bool>) {
      // Once the first element is aligned every later one is: the elements as they lie in memory.
      out.pad((sizeof(E) - out.pos % sizeof(E)) % sizeof(E));
      out.bytes(v.data(), sizeof(E) * v.size());
    } else {
      for (const auto& e : v) cdr_walk(out, e);
    }
  } else if constexpr (detail::is_bounded<T>::value) {
    cdr_walk(out, static_cast<std::uint32_t>(v.count));
    for (std::uint32_t i = 0; i < v.count; ++i) cdr_walk(out, v.items[i]);
  } else if constexpr (detail::is_fixed_string<T>::value) {
    const auto s = v.view();
    cdr_walk(out, static_cast<std::uint32_t>(s.size() + 1));
    out.bytes(s.data(), s.size());
    out.pad(1);  // the terminating NUL
  } else {
    static_assert(is_message_v<T>, "field type has no CDR encoding");
    v.visit([&out](const char*, const auto& f) { cdr_walk(out, f); });
  }
}

}  // namespace detail

/// Bytes of msg's CDR encoding, the 4-byte encapsulation header included [bytes].
template <class T>
std::size_t cdr_size(const T& msg) {
  detail::CdrCounter c;
  detail::cdr_walk(c, msg);
  return 4 + c.pos;
}

/// Reads what encode_cdr wrote; every read is bounds-checked and failure is sticky.
class CdrReader {
 public:
  CdrReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {
    if (size < 4 || data[0] != 0x00 || data[1] != 0x01) ok_ = false;
    pos_ = 4;
  }
  bool ok() const { return ok_; }

  template <class T>
  void value(T& v) {
    if (!ok_) return;
    if constexpr (std::is_enum_v<T>) {
      std::underlying_type_t<T> raw{};
      value(raw);
      v = static_cast<T>(raw);
    } else if constexpr (std::is_same_v<T, bool>) {
      if (!need(1)) return;
      v = data_[pos_++] != 0;
    } else if constexpr (std::is_arithmetic_v<T>) {
      align(sizeof(T));
      if (!need(sizeof(T))) return;
      std::memcpy(&v, data_ + pos_, sizeof(T));
      pos_ += sizeof(T);
    } else if constexpr (detail::is_std_array<T>::value) {
      for (auto& e : v) value(e);
    } else if constexpr (detail::is_bounded<T>::value) {
      std::uint32_t n = 0;
      value(n);
      if (n > T::capacity()) {
        ok_ = false;
        return;
      }
      v.count = n;
      for (std::uint32_t i = 0; i < n; ++i) value(v.items[i]);
    } else if constexpr (detail::is_fixed_string<T>::value) {
      std::uint32_t n = 0;
      value(n);
      if (n == 0 || n - 1 > T::capacity() || !need(n)) {
        ok_ = false;
        return;
      }
      v.assign(std::string_view(reinterpret_cast<const char*>(data_ + pos_), n - 1));
      pos_ += n;
    } else {
      static_assert(is_message_v<T>, "field type has no CDR decoding");
      v.visit([this](const char*, auto& f) { value(f); });
    }
  }

 private:
  bool need(std::size_t n) {
    if (pos_ + n > size_) ok_ = false;
    return ok_;
  }
  void align(std::size_t n) {
    const std::size_t rel = pos_ - 4;
    pos_ += (n - rel % n) % n;
  }
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

/// Appends the CDR encoding of msg (with encapsulation header) to out. Sizes the encoding
/// first and grows `out` once: growing it field by field cost more than the copying.
template <class T>
void encode_cdr(const T& msg, std::vector<std::uint8_t>& out) {
  const std::size_t at = out.size();
  out.resize(at + cdr_size(msg));  // zero-filled: padding, NULs and the header's options
  out[at + 1] = 0x01;              // CDR_LE
  detail::CdrFiller f{out.data() + at + 4};
  detail::cdr_walk(f, msg);
}

/// Decodes msg from CDR bytes; false if the bytes are short or malformed.
template <class T>
bool decode_cdr(const std::uint8_t* data, std::size_t size, T& msg) {
  CdrReader r(data, size);
  r.value(msg);
  return r.ok();
}

// ---------------------------------------------------------------------------------------------
// IDL schema
// ---------------------------------------------------------------------------------------------
namespace detail {

template <class T>
const char* idl_primitive() {
  if constexpr (std::is_same_v<T, bool>) return "boolean";
  if constexpr (std::is_same_v<T, double>) return "double";
  if constexpr (std::is_same_v<T, float>) return "float";
  if constexpr (std::is_same_v<T, std::int8_t>) return "int8";
  if constexpr (std::is_same_v<T, std::uint8_t>) return "uint8";
  if constexpr (std::is_same_v<T, std::int16_t>) return "int16";
  if constexpr (std::is_same_v<T, std::uint16_t>) return "uint16";
  if constexpr (std::is_same_v<T, std::int32_t>) return "int32";
  if constexpr (std::is_same_v<T, std::uint32_t>) return "uint32";
  if constexpr (std::is_same_v<T, std::int64_t>) return "int64";
  if constexpr (std::is_same_v<T, std::uint64_t>) return "uint64";
  return nullptr;
}

/// Collects struct definitions in dependency order, each once.
struct IdlBuilder {
  std::vector<std::string> names;
  std::string text;

  template <class T>
  std::string type_name() {
    if constexpr (std::is_enum_v<T>) {
      return idl_primitive<std::underlying_type_t<T>>();
    } else if constexpr (std::is_arithmetic_v<T>) {
      return idl_primitive<T>();
    } else if constexpr (detail::is_fixed_string<T>::value) {
      return "string<" + std::to_string(T::capacity()) + ">";
    } else if constexpr (detail::is_bounded<T>::value) {
      using E = std::decay_t<decltype(std::declval<T>().items[0])>;
      return "sequence<" + type_name<E>() + ", " + std::to_string(T::capacity()) + ">";
    } else {
      static_assert(is_message_v<T>, "field type has no IDL name");
      add<T>();
      return T::kTypeName;
    }
  }

  template <class T>
  void field(const char* name, const T&) {
    if constexpr (detail::is_std_array<T>::value) {
      using E = std::decay_t<decltype(std::declval<T>()[0])>;
      pending_ +=
          "  " + type_name<E>() + " " + name + "[" + std::to_string(std::tuple_size<T>::value) + "];\n";
    } else {
      pending_ += "  " + type_name<T>() + " " + name + ";\n";
    }
  }

  template <class T>
  void add() {
    const std::string full = T::kTypeName;
    for (const auto& n : names)
      if (n == full) return;
    names.push_back(full);
    const std::string saved = std::move(pending_);
    pending_.clear();
    T sample{};
    sample.visit([this](const char* n, const auto& f) { field(n, f); });
    std::string body = std::move(pending_);
    pending_ = saved;
    text += wrap_in_modules(full, body);
  }

 private:
  static std::string wrap_in_modules(const std::string& full, const std::string& body) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (std::size_t p; (p = full.find("::", start)) != std::string::npos; start = p + 2)
      parts.push_back(full.substr(start, p - start));
    const std::string leaf = full.substr(start);
    std::string out;
    for (const auto& m : parts) out += "module " + m + " {\n";
    out += "struct " + leaf + " {\n" + body + "};\n";
    for (std::size_t i = 0; i < parts.size(); ++i) out += "};\n";
    return out;
  }
  std::string pending_;
};
}  // namespace detail

/// OMG IDL text defining T and every struct it uses, dependencies first (MCAP `omgidl`).
template <class T>
std::string idl_schema() {
  detail::IdlBuilder b;
  b.add<T>();
  return b.text;
}

// ---------------------------------------------------------------------------------------------
// JSON and flattened columns
// ---------------------------------------------------------------------------------------------

/// Appends a JSON number; non-finite values become null (JSON has no NaN).
inline void append_json_number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  out += buf;
}

inline void append_json_string(std::string& out, std::string_view s) {
  out += '"';
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

/// Appends msg as JSON; nested messages are objects, arrays and sequences are arrays.
template <class T>
void append_json(std::string& out, const T& v) {
  if constexpr (std::is_enum_v<T>) {
    append_json(out, static_cast<std::underlying_type_t<T>>(v));
  } else if constexpr (std::is_same_v<T, bool>) {
    out += v ? "true" : "false";
  } else if constexpr (std::is_floating_point_v<T>) {
    append_json_number(out, v);
  } else if constexpr (std::is_arithmetic_v<T>) {
    out += std::to_string(v);
  } else if constexpr (detail::is_fixed_string<T>::value) {
    append_json_string(out, v.view());
  } else if constexpr (detail::is_std_array<T>::value || detail::is_bounded<T>::value) {
    out += '[';
    bool first = true;
    for (const auto& e : v) {
      if (!first) out += ',';
      first = false;
      append_json(out, e);
    }
    out += ']';
  } else {
    static_assert(is_message_v<T>, "field type has no JSON form");
    out += '{';
    bool first = true;
    v.visit([&](const char* name, const auto& f) {
      if (!first) out += ',';
      first = false;
      append_json_string(out, name);
      out += ':';
      append_json(out, f);
    });
    out += '}';
  }
}

/// Calls sink(column_name, value) for every scalar leaf, named "pose.x", "items.2.id", ...
/// Sequences are flattened up to their current count; strings are passed as string_view.
template <class T, class Sink>
void flatten(const T& v, const std::string& prefix, Sink&& sink) {
  if constexpr (std::is_enum_v<T>) {
    sink(prefix, static_cast<double>(static_cast<std::underlying_type_t<T>>(v)));
  } else if constexpr (std::is_arithmetic_v<T>) {
    sink(prefix, static_cast<double>(v));
  } else if constexpr (detail::is_fixed_string<T>::value) {
    sink(prefix, v.view());
  } else if constexpr (detail::is_std_array<T>::value || detail::is_bounded<T>::value) {
    std::size_t i = 0;
    for (const auto& e : v) flatten(e, prefix + "." + std::to_string(i++), sink);
  } else {
    static_assert(is_message_v<T>, "field type cannot be flattened");
    v.visit([&](const char* name, const auto& f) {
      flatten(f, prefix.empty() ? std::string(name) : prefix + "." + name, sink);
    });
  }
}

}  // namespace cohort
