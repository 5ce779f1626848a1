// Type-erased description of a message type, and the slot a published sample lives in.
//
// A Slot holds the latest sample of one output port. Inputs point at the slot of the output
// they are connected to, so a hop between components is a pointer read, not a copy.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "framework/core/delivery.h"
#include "framework/core/serialize.h"

namespace cohort {

struct MsgType;

/// The latest sample of one output port, with when it was published.
struct Slot {
  const MsgType* type = nullptr;
  void* data = nullptr;       ///< points at the typed value inside the derived slot
  std::int64_t stamp_ns = 0;  ///< simulated time of the last publish [ns]
  std::uint64_t seq = 0;      ///< number of publishes so far; 0 means never published
  virtual ~Slot() = default;
};

template <class T>
struct TypedSlot final : Slot {
  T value{};
  explicit TypedSlot(const MsgType* t) {
    type = t;
    data = &value;
  }
};

/// Everything the framework needs to handle a message without knowing its C++ type.
struct MsgType {
  std::string name;      ///< IDL name, e.g. "cohort::msgs::Pose2"
  std::size_t size = 0;  ///< sizeof the C++ struct [bytes]
  std::unique_ptr<Slot> (*make_slot)(const MsgType*) = nullptr;
  void (*encode_cdr)(const void* msg, std::vector<std::uint8_t>& out) = nullptr;
  bool (*decode_cdr)(const std::uint8_t* data, std::size_t size, void* msg) = nullptr;
  void (*to_json)(const void* msg, std::string& out) = nullptr;
  void (*copy)(const void* from, void* to) = nullptr;
  bool (*equal)(const void* a, const void* b) = nullptr;
  /// Flattened scalar columns: sink(name, double) or sink(name, string_view) via callbacks.
  void (*flatten)(const void* msg, void* sink_ctx, void (*num)(void*, const std::string&, double),
                  void (*str)(void*, const std::string&, std::string_view)) = nullptr;
  std::string (*idl)() = nullptr;  ///< OMG IDL schema text
  /// How its samples travel between processes unless a connection says otherwise: the struct's
  /// `static constexpr Delivery kDelivery`, State when it declares none.
  Delivery delivery = Delivery::State;
};

/// Puts a slot back to never published, holding a default value, in place (whatever points at
/// it keeps pointing at it).
inline void reset_slot(Slot& s) {
  const std::unique_ptr<Slot> fresh = s.type->make_slot(s.type);
  s.type->copy(fresh->data, s.data);
  s.stamp_ns = 0;
  s.seq = 0;
}

namespace detail {
template <class T, class = void>
struct declared_delivery {
  static constexpr Delivery value = Delivery::State;
};
template <class T>
struct declared_delivery<T, std::void_t<decltype(T::kDelivery)>> {
  static constexpr Delivery value = T::kDelivery;
};

template <class T>
bool fields_equal(const T& a, const T& b) {
  std::vector<std::uint8_t> ea, eb;
  encode_cdr(a, ea);
  encode_cdr(b, eb);
  return ea == eb;
}
}  // namespace detail

/// The one MsgType instance for T (a COHORT_MESSAGE struct).
template <class T>
const MsgType* msg_type() {
  static_assert(is_message_v<T>, "port types must be declared with COHORT_MESSAGE");
  // Messages are fixed-size values: slots, the recorder's queue and replays copy them as bytes.
  static_assert(std::is_trivially_copyable_v<T>,
                "messages must be trivially copyable (no std::string/vector)");
  static const MsgType t = [] {
    MsgType m;
    m.name = T::kTypeName;
    m.size = sizeof(T);
    m.make_slot = [](const MsgType* self) -> std::unique_ptr<Slot> {
      return std::make_unique<TypedSlot<T>>(self);
    };
    m.encode_cdr = [](const void* msg, std::vector<std::uint8_t>& out) {
      cohort::encode_cdr(*static_cast<const T*>(msg), out);
    };
    m.decode_cdr = [](const std::uint8_t* d, std::size_t n, void* msg) {
      return cohort::decode_cdr(d, n, *static_cast<T*>(msg));
    };
    m.to_json = [](const void* msg, std::string& out) { append_json(out, *static_cast<const T*>(msg)); };
    m.copy = [](const void* from, void* to) { *static_cast<T*>(to) = *static_cast<const T*>(from); };
    m.equal = [](const void* a, const void* b) {
      return detail::fields_equal(*static_cast<const T*>(a), *static_cast<const T*>(b));
    };
    m.flatten = [](const void* msg, void* ctx, void (*num)(void*, const std::string&, double),
                   void (*str)(void*, const std::string&, std::string_view)) {
      struct Sink {
        void* ctx;
        void (*num)(void*, const std::string&, double);
        void (*str)(void*, const std::string&, std::string_view);
        void operator()(const std::string& n, double v) const { num(ctx, n, v); }
        void operator()(const std::string& n, std::string_view v) const { str(ctx, n, v); }
      };
      cohort::flatten(*static_cast<const T*>(msg), std::string(), Sink{ctx, num, str});
    };
    m.idl = [] { return idl_schema<T>(); };
    m.delivery = detail::declared_delivery<T>::value;
    return m;
  }();
  return &t;
}

}  // namespace cohort
