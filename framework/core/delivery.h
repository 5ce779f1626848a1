// How the samples of a topic travel between processes: the `qos:` of a graph file's connection
// and a message type's default. In one process every kind behaves the same (a hop is a pointer
// read); a transport maps each kind to its settings (framework/dds/qos.h).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace cohort {

/// Kinds of delivery, weakest first: each asks for at least what the one before it does, so
/// the strongest of several is always one of them.
enum class Delivery {
  /// Latest-value state (poses, estimates, commands): a lost sample is not sent again, because
  /// its successor replaces it; a late joiner waits for the next one.
  State,
  /// Latest-value state that is sent again when lost (a value published rarely, where waiting
  /// for the next one would cost a period).
  ReliableState,
  /// Latest-value state kept for late joiners: a process that starts later gets the last sample
  /// at once (a map, static obstacles, a configuration published once).
  Latched,
  /// Events that must not be lost (mode switches): sent again when lost, and a late joiner gets
  /// the recent ones (the last 16).
  Event,
};

/// The name a graph file uses: "state", "reliable_state", "latched", "event".
const char* delivery_name(Delivery d);
/// The kind named `name`, or nullopt.
std::optional<Delivery> parse_delivery(std::string_view name);
/// Every name, weakest first, comma-separated (for error messages).
std::string delivery_names();
/// The one that asks for more.
Delivery strongest(Delivery a, Delivery b);

}  // namespace cohort
