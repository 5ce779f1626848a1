// cohort info FILE: what a recording holds (like `mcap info`): duration, channels with counts,
// rates and schemas, compression, metadata; problems found while reading as warnings.
#include <algorithm>
#include <array>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>

#include "framework/cli/commands.h"
#include "framework/record/mcap_reader.h"
#include "framework/record/open_or_report.h"

namespace cohort {
namespace {

std::string bytes(std::uint64_t n) {
  char b[32];
  if (n < 10000)
    std::snprintf(b, sizeof b, "%llu B", static_cast<unsigned long long>(n));
  else if (n < 10000000)
    std::snprintf(b, sizeof b, "%.1f kB", static_cast<double>(n) / 1e3);
  else
    std::snprintf(b, sizeof b, "%.1f MB", static_cast<double>(n) / 1e6);
  return b;
}

int info(const std::string& path) {
  record::McapReader reader;
  if (!record::open_or_report(path, reader, "info")) return kBadInput;

  const record::Statistics& st = reader.statistics();
  const double t0 = static_cast<double>(st.message_start_time) * 1e-9;
  const double t1 = static_cast<double>(st.message_end_time) * 1e-9;
  const double duration = st.message_count ? t1 - t0 : 0.0;
  std::printf("file:        %s (%s, %s)\n", path.c_str(), bytes(reader.file_size()).c_str(),
              reader.indexed() ? "indexed" : "no usable summary: read by scanning");
  std::printf("library:     %s\n", reader.header().library.c_str());
  std::printf("duration:    %.3f s (%.3f s to %.3f s)\n", duration, t0, t1);
  std::printf("messages:    %llu in %zu chunks\n", static_cast<unsigned long long>(st.message_count),
              reader.chunk_indexes().size());

  std::map<std::string, std::array<std::uint64_t, 3>> comp;  // chunks, compressed, uncompressed
  for (const auto& c : reader.chunk_indexes()) {
    auto& e = comp[c.compression.empty() ? "none" : c.compression];
    e[0] += 1, e[1] += c.compressed_size, e[2] += c.uncompressed_size;
  }
  for (const auto& [name, e] : comp)
    std::printf("compression: %s: %llu chunks, %s -> %s (%.0f%%)\n", name.c_str(),
                static_cast<unsigned long long>(e[0]), bytes(e[2]).c_str(), bytes(e[1]).c_str(),
                e[2] ? 100.0 * static_cast<double>(e[1]) / static_cast<double>(e[2]) : 0.0);

  std::size_t w = 5;
  for (const auto& [id, ch] : reader.channels()) w = std::max(w, ch.topic.size());
  std::printf("channels:    %zu\n", reader.channels().size());
  std::printf("  %4s  %-*s %10s %10s  %s\n", "id", static_cast<int>(w), "topic", "messages", "rate",
              "schema");
  for (const auto& [id, ch] : reader.channels()) {
    auto it = st.channel_message_counts.find(id);
    const std::uint64_t n = it == st.channel_message_counts.end() ? 0 : it->second;
    auto s = reader.schemas().find(ch.schema_id);
    const std::string schema =
        s == reader.schemas().end() ? "(none)" : s->second.name + " [" + s->second.encoding + "]";
    char rate[32] = "-";
    if (duration > 0 && n > 1)
      std::snprintf(rate, sizeof rate, "%.2f Hz", static_cast<double>(n - 1) / duration);
    std::printf("  %4u  %-*s %10llu %10s  %s (%s)\n", id, static_cast<int>(w), ch.topic.c_str(),
                static_cast<unsigned long long>(n), rate, schema.c_str(), ch.message_encoding.c_str());
  }
  std::printf("metadata:    %zu\n", reader.metadata().size());
  for (const auto& m : reader.metadata()) {
    std::printf("  %s\n", m.name.c_str());
    for (const auto& [k, v] : m.entries) {
      if (v.find('\n') != std::string::npos) {
        std::printf("    %-18s (%lld lines of text)\n", k.c_str(),
                    static_cast<long long>(std::count(v.begin(), v.end(), '\n')));
      } else {
        std::printf("    %-18s %s\n", k.c_str(), v.c_str());
      }
    }
  }
  return kOk;
}

}  // namespace

void add_info_command(CLI::App& app, int& exit_code) {
  auto path = std::make_shared<std::string>();
  CLI::App* cmd =
      app.add_subcommand("info", "Describe a recording: duration, channels, rates, schemas, metadata");
  cmd->add_option("file", *path, "MCAP recording")->required();
  cmd->callback([path, &exit_code] { exit_code = info(*path); });
}

}  // namespace cohort
