// What a run loop's gate asks of the loop before a tick (or, in a dry replay, before a message):
// the vocabulary shared by the executor's run loop (RunOptions::gate), the dry replay's loop and
// the live server's run control (framework/live/run_control.h), which answers it.
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>

namespace cohort {

struct GateAction {
  /// Pacing restarts at this tick (after a hold, a step or a new rate), so a run that was held
  /// does not rush to catch up.
  bool repace = false;
  /// First move to this time [ns] as fast as possible: run ahead to it, or, when it lies behind,
  /// start over from the beginning and run up to it. The loop then consults the gate again before
  /// it goes on.
  std::optional<std::int64_t> seek_ns;
};

/// Consults `gate` (GateAction(double& rate)) before a tick, carrying out each seek it asks for
/// with seek(t_ns) and consulting it again after each, until it asks for none or *stop is set.
/// `rate` takes the rate it asks for unless `rate_fixed`. Returns whether pacing restarts (asked
/// for, a new rate, or a seek).
template <class Gate, class Seek>
bool consult_gate(const Gate& gate, double& rate, bool rate_fixed, const std::atomic<bool>* stop,
                  Seek&& seek) {
  bool repace = false;
  for (;;) {
    double asked = rate;
    const GateAction a = gate(asked);
    if (!rate_fixed && asked != rate) {  // a pacer counts at the rate it started with
      rate = asked;
      repace = true;
    }
    repace = repace || a.repace;
    if (!a.seek_ns) return repace;
    seek(*a.seek_ns);
    repace = true;
    if (stop && stop->load(std::memory_order_relaxed)) return repace;
  }
}

}  // namespace cohort
