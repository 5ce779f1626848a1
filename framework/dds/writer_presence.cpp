#include "framework/dds/writer_presence.h"

#include <algorithm>
#include <cstdio>

namespace cohort::dds {
namespace {

std::string at(std::int64_t now_ns) {
  char buf[40];
  std::snprintf(buf, sizeof buf, " at t=%.3f s", static_cast<double>(now_ns) * 1e-9);
  return buf;
}

}  // namespace

void WriterPresence::update(std::uint64_t writer, const std::string& process, const std::string& topic,
                            Change change, std::int64_t now_ns) {
  const auto known = owner_.find(writer);
  const std::string name = known != owner_.end() ? known->second : process;
  auto [it, fresh] = processes_.try_emplace(name);
  Process& p = it->second;
  if (fresh) {
    p.count.process = name;
    p.order = processes_.size();
  }
  owner_[writer] = name;
  switch (change) {
    case Change::Alive:
      p.alive.insert(writer);
      if (p.gone) {
        p.gone = false;
        ++p.count.back;
        note_("dds: " + name + " back (alive on " + topic + ")" + at(now_ns));
      }
      break;
    case Change::Lost:
      p.alive.erase(writer);
      if (p.alive.empty() && !p.gone) {
        p.gone = true;
        ++p.count.gone;
        note_("dds: " + name + " gone (liveliness lost on " + topic + ")" + at(now_ns));
      }
      break;
    case Change::Removed:
      p.alive.erase(writer);
      owner_.erase(writer);
      break;
  }
}

std::vector<WriterPresence::Count> WriterPresence::counts() const {
  std::vector<std::pair<std::size_t, Count>> ordered;
  for (const auto& [name, p] : processes_)
    if (p.count.gone > 0) ordered.emplace_back(p.order, p.count);
  std::sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Count> out;
  for (auto& [order, c] : ordered) out.push_back(std::move(c));
  return out;
}

WriterPresence::Change liveliness_change(std::int32_t alive_change, std::int32_t not_alive_change) {
  if (alive_change > 0) return WriterPresence::Change::Alive;
  if (alive_change < 0 && not_alive_change > 0) return WriterPresence::Change::Lost;
  return WriterPresence::Change::Removed;
}

}  // namespace cohort::dds
