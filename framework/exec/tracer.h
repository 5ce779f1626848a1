// Tracer: a sink that writes every sample it receives as one JSON line,
// {"t":<stamp [s]>,"topic":"component.port","msg":{...}} (`cohort run --trace FILE`).
#pragma once

#include <fstream>
#include <string>

#include "framework/core/io.h"

namespace cohort {

class Tracer final : public Sink {
 public:
  /// Creates the file; throws std::runtime_error when it cannot be written.
  explicit Tracer(const std::string& path);
  void on_sample(const Topic& topic, const Slot& sample) override;
  /// Flushes; false when writing failed.
  bool finish();

 private:
  std::ofstream out_;
  std::string line_;  // reused: one allocation for the run
};

}  // namespace cohort
