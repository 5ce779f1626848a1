#include "tests/dds/split_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "framework/record/mcap_reader.h"

namespace cohort::testing {
namespace {

/// The NUL-separated words of /proc/PID/cmdline.
std::vector<std::string> cmdline(const std::string& pid_dir) {
  std::ifstream in(pid_dir + "/cmdline", std::ios::binary);
  std::vector<std::string> words;
  for (std::string w; std::getline(in, w, '\0');) words.push_back(w);
  return words;
}

pid_t parent_of(const std::string& pid_dir) {
  std::ifstream in(pid_dir + "/stat");
  std::string line;
  std::getline(in, line);
  const std::size_t close = line.rfind(')');  // the name in parentheses may hold spaces
  if (close == std::string::npos) return -1;
  std::istringstream rest(line.substr(close + 2));
  char state;
  pid_t ppid = -1;
  rest >> state >> ppid;
  return ppid;
}

template <class F>
void each_process(F f) {
  for (const auto& e : std::filesystem::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.empty() || !std::all_of(name.begin(), name.end(), ::isdigit)) continue;
    f(static_cast<pid_t>(std::stol(name)), e.path().string());
  }
}

}  // namespace

Channels read_channels(const std::vector<std::string>& files) {
  Channels out;
  for (const std::string& f : files) {
    record::McapReader reader;
    if (!reader.open(f)) {
      ADD_FAILURE() << f << ": " << reader.error();
      continue;
    }
    std::map<std::uint16_t, std::string> topic;
    for (const auto& [id, ch] : reader.channels()) {
      EXPECT_EQ(out.schema.count(ch.topic), 0u) << ch.topic << " is in two recordings";
      topic[id] = ch.topic;
      const auto s = reader.schemas().find(ch.schema_id);
      out.schema[ch.topic] = s == reader.schemas().end() ? "" : s->second.name;
      out.messages[ch.topic];
    }
    auto cursor = reader.messages();
    while (const record::Message* m = cursor.next())
      out.messages[topic[m->channel_id]].push_back(
          {m->log_time, m->publish_time, std::vector<std::uint8_t>(m->data, m->data + m->size)});
  }
  return out;
}

std::map<std::string, pid_t> processes_of(pid_t parent) {
  std::map<std::string, pid_t> found;
  each_process([&](pid_t pid, const std::string& dir) {
    if (parent_of(dir) != parent) return;
    const std::vector<std::string> words = cmdline(dir);
    for (std::size_t i = 0; i + 1 < words.size(); ++i)
      if (words[i] == "--process") found[words[i + 1]] = pid;
  });
  return found;
}

std::vector<pid_t> processes_with(const std::vector<std::string>& words) {
  std::vector<pid_t> found;
  each_process([&](pid_t pid, const std::string& dir) {
    const std::vector<std::string> have = cmdline(dir);
    for (const std::string& w : words)
      if (std::find(have.begin(), have.end(), w) == have.end()) return;
    found.push_back(pid);
  });
  return found;
}

}  // namespace cohort::testing
