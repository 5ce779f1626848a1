#include "framework/core/delivery.h"

namespace cohort {
namespace {

constexpr Delivery kAll[] = {Delivery::State, Delivery::ReliableState, Delivery::Latched, Delivery::Event};

}  // namespace

const char* delivery_name(Delivery d) {
  switch (d) {
    case Delivery::State: return "state";
    case Delivery::ReliableState: return "reliable_state";
    case Delivery::Latched: return "latched";
    case Delivery::Event: return "event";
  }
  return "state";
}

std::optional<Delivery> parse_delivery(std::string_view name) {
  for (const Delivery d : kAll)
    if (name == delivery_name(d)) return d;
  return std::nullopt;
}

std::string delivery_names() {
  std::string out;
  for (const Delivery d : kAll) out += (out.empty() ? "" : ", ") + std::string(delivery_name(d));
  return out;
}

Delivery strongest(Delivery a, Delivery b) {
  return static_cast<int>(a) >= static_cast<int>(b) ? a : b;
}

}  // namespace cohort
