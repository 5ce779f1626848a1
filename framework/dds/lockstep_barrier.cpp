// LockstepLink: the start barrier (see lockstep_link.h).
#include <map>
#include <stdexcept>

#include "framework/dds/idl.h"
#include "framework/dds/lockstep_link_impl.h"

namespace cohort::dds {
namespace {

bool has(const std::vector<MatchedEndpoint>& matched, const Guid& g) {
  for (const MatchedEndpoint& m : matched)
    if (m.participant == g) return true;
  return false;
}

void add_unique(std::vector<std::string>& list, const std::string& s) {
  for (const std::string& x : list)
    if (x == s) return;
  list.push_back(s);
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

std::vector<std::string> LockstepLink::Impl::unmatched() {
  std::vector<std::string> out;
  std::map<std::string, Guid> guid;
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& p : peers) {
      if (!p->seen) {
        add_unique(out, p->name);
        continue;
      }
      if (p->latest.run != plan.run)
        throw std::runtime_error("process " + p->name +
                                 " runs another graph, clock or seed than this one; start every process with "
                                 "the same graph file, --set, --duration and --seed");
      guid[p->name] = p->latest.participant;
    }
  }
  const std::vector<MatchedEndpoint> status_readers = matched_readers(status_writer);
  for (const auto& [name, g] : guid)
    if (!has(status_readers, g)) add_unique(out, name);
  for (const auto& ex : exports) {
    const std::vector<MatchedEndpoint> readers = matched_readers(ex->writer);
    for (const std::string& c : ex->consumers) {
      const auto g = guid.find(c);
      if (g != guid.end() && !has(readers, g->second)) add_unique(out, c);
    }
  }
  for (const auto& im : imports) {
    const auto g = guid.find(im->producer);
    if (g == guid.end()) continue;
    const MatchedEndpoint* producer = nullptr;
    const std::vector<MatchedEndpoint> writers = matched_writers(im->reader);
    for (const MatchedEndpoint& w : writers)
      if (w.participant == g->second) producer = &w;
    if (!producer) {
      add_unique(out, im->producer);
      continue;
    }
    const std::uint64_t ours = idl_hash(*im->type);
    if (producer->idl_hash && *producer->idl_hash != ours)
      throw std::runtime_error("lockstep: process " + im->producer + " writes " + im->dds_topic + " as " +
                               im->type->name + " with another IDL (hash " +
                               idl_hash_hex(*producer->idl_hash) + ", here " + idl_hash_hex(ours) +
                               "); compare `cohort idl " + im->type->name + "` on both sides");
    im->writer.store(producer->handle, std::memory_order_release);
  }
  return out;
}

bool LockstepLink::start(std::chrono::milliseconds timeout, const std::atomic<bool>* stop) {
  Impl& m = *impl_;
  using clock = std::chrono::steady_clock;
  const auto deadline = clock::now() + timeout;
  auto timed_out = [&](const std::vector<std::string>& missing) {
    char after[32];
    std::snprintf(after, sizeof after, "%g", std::chrono::duration<double>(timeout).count());
    return std::runtime_error("after " + std::string(after) + " s, processes not seen: " + joined(missing) +
                              " (each runs `cohort run GRAPH --process NAME` with the same graph, "
                              "in DDS domain " +
                              std::to_string(m.participant.options().domain) + ", on a network both reach)");
  };
  auto poll = [&] {  // matching is not signalled: look again shortly
    std::unique_lock<std::mutex> lock(m.mutex);
    m.changed.wait_for(lock, std::chrono::milliseconds(5));
  };
  m.publish(RunState::Joining);
  for (;;) {
    if (m.failed.load(std::memory_order_acquire)) throw std::runtime_error(m.failure());
    if (stop && stop->load(std::memory_order_relaxed)) return false;
    const std::vector<std::string> missing = m.unmatched();
    if (missing.empty()) break;
    if (clock::now() >= deadline) throw timed_out(missing);
    poll();
  }
  m.publish(RunState::Ready);
  for (;;) {
    if (m.failed.load(std::memory_order_acquire)) throw std::runtime_error(m.failure());
    if (stop && stop->load(std::memory_order_relaxed)) return false;
    std::vector<std::string> waiting;
    {
      std::lock_guard<std::mutex> lock(m.mutex);
      for (const auto& p : m.peers)
        if (!p->seen || p->latest.state == RunState::Joining) waiting.push_back(p->name);
    }
    if (waiting.empty()) return true;
    if (clock::now() >= deadline) throw timed_out(waiting);
    poll();
  }
}

}  // namespace cohort::dds
