#include "framework/exec/tracer.h"

#include <cstdio>
#include <stdexcept>

namespace cohort {

Tracer::Tracer(const std::string& path) : out_(path, std::ios::binary) {
  if (!out_) throw std::runtime_error("cannot write trace file '" + path + "'");
}

void Tracer::on_sample(const Topic& topic, const Slot& s) {
  line_.clear();
  char head[64];
  std::snprintf(head, sizeof head, "{\"t\":%.9f,\"topic\":", static_cast<double>(s.stamp_ns) * 1e-9);
  line_ += head;
  append_json_string(line_, topic.name);
  line_ += ",\"msg\":";
  topic.type->to_json(s.data, line_);
  line_ += "}\n";
  out_.write(line_.data(), static_cast<std::streamsize>(line_.size()));
}

bool Tracer::finish() {
  return static_cast<bool>(out_.flush());
}

}  // namespace cohort
