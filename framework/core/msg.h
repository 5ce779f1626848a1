// Message reflection: the one source of truth for a message type.
//
// A message is a plain struct that names its type and lists its fields with COHORT_MESSAGE. From
// that list come the CDR encoding (recordings, and DDS later), the OMG IDL schema (MCAP `omgidl`,
// Foxglove), JSON (`cohort run --trace`) and flattened columns (CSV export, `cohort rerun`).
// Field types: arithmetic types, enums, nested messages, std::array<T, N>, Bounded<T, N> (a
// sequence with a fixed capacity) and FixedString<N>.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>

namespace cohort {

/// A string of at most N characters stored inline, so messages stay fixed-size.
template <std::size_t N>
struct FixedString {
  std::array<char, N + 1> chars{};  ///< NUL-terminated

  FixedString() = default;
  FixedString(std::string_view s) { assign(s); }  // NOLINT(google-explicit-constructor)
  FixedString(const char* s) { assign(s); }       // NOLINT(google-explicit-constructor)
  /// Copies s, cutting it at N characters.
  void assign(std::string_view s) {
    const std::size_t n = s.size() < N ? s.size() : N;
    std::memcpy(chars.data(), s.data(), n);
    chars[n] = '\0';
  }
  std::string_view view() const { return std::string_view(chars.data()); }
  std::string str() const { return std::string(view()); }
  static constexpr std::size_t capacity() { return N; }
  bool operator==(const FixedString& o) const { return view() == o.view(); }
  bool operator!=(const FixedString& o) const { return !(*this == o); }
};

/// A sequence of at most N elements stored inline (IDL `sequence<T, N>`).
template <class T, std::size_t N>
struct Bounded {
  std::uint32_t count = 0;  ///< number of valid elements
  std::array<T, N> items{};

  static constexpr std::size_t capacity() { return N; }
  std::size_t size() const { return count; }
  bool empty() const { return count == 0; }
  bool full() const { return count == N; }
  void clear() { count = 0; }
  /// Appends v; returns false (and drops v) when full.
  bool push_back(const T& v) {
    if (count == N) return false;
    items[count++] = v;
    return true;
  }
  T& operator[](std::size_t i) { return items[i]; }
  const T& operator[](std::size_t i) const { return items[i]; }
  T* begin() { return items.data(); }
  T* end() { return items.data() + count; }
  const T* begin() const { return items.data(); }
  const T* end() const { return items.data() + count; }
  bool operator==(const Bounded& o) const {
    if (count != o.count) return false;
    for (std::uint32_t i = 0; i < count; ++i)
      if (!(items[i] == o.items[i])) return false;
    return true;
  }
  bool operator!=(const Bounded& o) const { return !(*this == o); }
};

namespace detail {
template <class T>
struct is_std_array : std::false_type {};
template <class T, std::size_t N>
struct is_std_array<std::array<T, N>> : std::true_type {};
template <class T>
struct is_bounded : std::false_type {};
template <class T, std::size_t N>
struct is_bounded<Bounded<T, N>> : std::true_type {};
template <class T>
struct is_fixed_string : std::false_type {};
template <std::size_t N>
struct is_fixed_string<FixedString<N>> : std::true_type {};

struct NoopVisitor {
  template <class F>
  void operator()(const char*, const F&) const {}
};
template <class T, class = void>
struct has_fields : std::false_type {};
template <class T>
struct has_fields<
    T, std::void_t<decltype(std::declval<const T&>().visit(NoopVisitor{})), decltype(T::kTypeName)>>
    : std::true_type {};
}  // namespace detail

/// True for a struct declared with COHORT_MESSAGE.
template <class T>
inline constexpr bool is_message_v = detail::has_fields<T>::value;

}  // namespace cohort

// --- field-list macro -------------------------------------------------------------------------
// COHORT_FOR_EACH(m, a, b, c) expands to m(a) m(b) m(c), for up to 24 fields; COHORT_MESSAGE uses
// it to write visit(v) calling v("a", a); v("b", b); ... (const and not).
#define COHORT_FE_1(m, x) m(x)
#define COHORT_FE_2(m, x, ...) m(x) COHORT_FE_1(m, __VA_ARGS__)
#define COHORT_FE_3(m, x, ...) m(x) COHORT_FE_2(m, __VA_ARGS__)
#define COHORT_FE_4(m, x, ...) m(x) COHORT_FE_3(m, __VA_ARGS__)
#define COHORT_FE_5(m, x, ...) m(x) COHORT_FE_4(m, __VA_ARGS__)
#define COHORT_FE_6(m, x, ...) m(x) COHORT_FE_5(m, __VA_ARGS__)
#define COHORT_FE_7(m, x, ...) m(x) COHORT_FE_6(m, __VA_ARGS__)
#define COHORT_FE_8(m, x, ...) m(x) COHORT_FE_7(m, __VA_ARGS__)
#define COHORT_FE_9(m, x, ...) m(x) COHORT_FE_8(m, __VA_ARGS__)
#define COHORT_FE_10(m, x, ...) m(x) COHORT_FE_9(m, __VA_ARGS__)
#define COHORT_FE_11(m, x, ...) m(x) COHORT_FE_10(m, __VA_ARGS__)
#define COHORT_FE_12(m, x, ...) m(x) COHORT_FE_11(m, __VA_ARGS__)
#define COHORT_FE_13(m, x, ...) m(x) COHORT_FE_12(m, __VA_ARGS__)
#define COHORT_FE_14(m, x, ...) m(x) COHORT_FE_13(m, __VA_ARGS__)
#define COHORT_FE_15(m, x, ...) m(x) COHORT_FE_14(m, __VA_ARGS__)
#define COHORT_FE_16(m, x, ...) m(x) COHORT_FE_15(m, __VA_ARGS__)
#define COHORT_FE_17(m, x, ...) m(x) COHORT_FE_16(m, __VA_ARGS__)
#define COHORT_FE_18(m, x, ...) m(x) COHORT_FE_17(m, __VA_ARGS__)
#define COHORT_FE_19(m, x, ...) m(x) COHORT_FE_18(m, __VA_ARGS__)
#define COHORT_FE_20(m, x, ...) m(x) COHORT_FE_19(m, __VA_ARGS__)
#define COHORT_FE_21(m, x, ...) m(x) COHORT_FE_20(m, __VA_ARGS__)
#define COHORT_FE_22(m, x, ...) m(x) COHORT_FE_21(m, __VA_ARGS__)
#define COHORT_FE_23(m, x, ...) m(x) COHORT_FE_22(m, __VA_ARGS__)
#define COHORT_FE_24(m, x, ...) m(x) COHORT_FE_23(m, __VA_ARGS__)
#define COHORT_FE_PICK(_1, _2, _3, _4, _5, _6, _7, _8, _9, _10, _11, _12, _13, _14, _15, _16, _17, _18, _19, \
                       _20, _21, _22, _23, _24, NAME, ...)                                                   \
  NAME
#define COHORT_FOR_EACH(m, ...)                                                                             \
  COHORT_FE_PICK(__VA_ARGS__, COHORT_FE_24, COHORT_FE_23, COHORT_FE_22, COHORT_FE_21, COHORT_FE_20,         \
                 COHORT_FE_19, COHORT_FE_18, COHORT_FE_17, COHORT_FE_16, COHORT_FE_15, COHORT_FE_14,        \
                 COHORT_FE_13, COHORT_FE_12, COHORT_FE_11, COHORT_FE_10, COHORT_FE_9, COHORT_FE_8,          \
                 COHORT_FE_7, COHORT_FE_6, COHORT_FE_5, COHORT_FE_4, COHORT_FE_3, COHORT_FE_2, COHORT_FE_1) \
  (m, __VA_ARGS__)
#define COHORT_VISIT_ONE(f) cohort_v(#f, f);

/// Declares a message: its IDL name ("cohort::msgs::Pose2") and its fields in wire order.
#define COHORT_MESSAGE(type_name, ...)                \
  static constexpr const char* kTypeName = type_name; \
  template <class V>                                  \
  void visit(V&& cohort_v) {                          \
    COHORT_FOR_EACH(COHORT_VISIT_ONE, __VA_ARGS__)    \
  }                                                   \
  template <class V>                                  \
  void visit(V&& cohort_v) const {                    \
    COHORT_FOR_EACH(COHORT_VISIT_ONE, __VA_ARGS__)    \
  }
