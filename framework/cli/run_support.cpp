#include "framework/cli/run_support.h"

#include <cstdio>
#include <stdexcept>

namespace cohort {

std::map<std::string, std::string> overrides_of(const std::vector<std::string>& sets, double duration_s) {
  std::map<std::string, std::string> m;
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    if (eq != std::string::npos) m[s.substr(0, eq)] = s.substr(eq + 1);
  }
  if (duration_s > 0) m["clock.duration"] = std::to_string(duration_s);
  return m;
}

std::unique_ptr<record::RunRecording> record_topics(const std::string& path, const std::string& topics,
                                                    const record::Metadata& run, Executor& ex) {
  auto rec = std::make_unique<record::RunRecording>(path, run, ex.spec().clock.mode == ClockMode::Wall);
  const record::TopicFilter filter(topics);
  std::size_t n = 0;
  for (std::size_t i = 0; i < ex.topics().size(); ++i) {
    const Topic& t = ex.topics()[i];
    if (!filter.matches(t.name)) continue;
    const auto id = rec->add(t.name, t.type);
    record::RunRecording* r = rec.get();
    ex.on_publish(static_cast<int>(i), [r, id](const Topic&, const Slot& s) { r->push(id, s); });
    ++n;
  }
  if (n == 0) throw std::invalid_argument("--topics '" + topics + "' matches no topic of the graph");
  return rec;
}

void print_warnings(const Executor& ex) {
  for (std::size_t i = 0; i < ex.size(); ++i)
    for (const auto& w : ex.context(i).warnings())
      std::fprintf(stderr, "warning: %s: %s (x%llu, first at %.3f s)\n", ex.name(i).c_str(), w.what,
                   static_cast<unsigned long long>(w.count), static_cast<double>(w.first_ns) * 1e-9);
}

}  // namespace cohort
