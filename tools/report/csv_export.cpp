#include "tools/report/csv_export.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <unordered_map>

#include "tools/report/number_text.h"
#include "tools/report/read_progress.h"

namespace cohort::report {

namespace {

// Column names in order of first appearance, and where each name sits.
struct Columns {
  std::vector<std::string> names;
  std::unordered_map<std::string, std::size_t> index;
  std::size_t add(const std::string& n) {
    const auto [it, inserted] = index.emplace(n, names.size());
    if (inserted) names.push_back(n);
    return it->second;
  }
};

std::string csv_cell(std::string_view s) {
  if (s.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(s);
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

// Pass 1's MsgType::flatten sinks: ctx is the Columns learning the names of a channel.
void learn_number(void* ctx, const std::string& name, double) {
  static_cast<Columns*>(ctx)->add(name);
}
void learn_text(void* ctx, const std::string& name, std::string_view) {
  static_cast<Columns*>(ctx)->add(name);
}

// One row being filled by MsgType::flatten in pass 2, one cell per known column.
struct Row {
  const Columns* columns;
  std::vector<std::string> cells;
};

void put(Row& row, const std::string& name, std::string text) {
  const auto it = row.columns->index.find(name);
  if (it != row.columns->index.end()) row.cells[it->second] = std::move(text);
}
void put_number(void* ctx, const std::string& name, double v) {
  put(*static_cast<Row*>(ctx), name, number_text(v));
}
void put_text(void* ctx, const std::string& name, std::string_view v) {
  put(*static_cast<Row*>(ctx), name, csv_cell(v));
}

std::string hex(const std::uint8_t* p, std::size_t n) {
  static const char* digits = "0123456789abcdef";
  std::string s;
  s.reserve(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    s += digits[p[i] >> 4];
    s += digits[p[i] & 15];
  }
  return s;
}

struct ChannelJob {
  const MsgType* type = nullptr;  // nullptr: hex
  std::unique_ptr<Slot> storage;  // a decoded message
  Columns columns;
  std::ofstream out;
  std::size_t file = 0;  // index into result.files
};

// The export of each channel, by channel id; carried through the steps of export_csv.
using Jobs = std::map<std::uint16_t, ChannelJob>;

bool make_output_dir(const std::string& dir, std::string& error) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    error = dir + ": cannot create the output directory" + (ec ? " (" + ec.message() + ")" : std::string());
    return false;
  }
  return true;
}

// The type that decodes channel `ch`, or nullptr (with a warning in `result`) when its bytes are
// exported as hex.
const MsgType* decoder_of(const record::McapReader& reader, const record::Channel& ch, const MsgTypes& types,
                          ExportResult& result) {
  const auto s = reader.schemas().find(ch.schema_id);
  const std::string schema = s == reader.schemas().end() ? std::string() : s->second.name;
  const MsgType* type = nullptr;
  if (s != reader.schemas().end() && s->second.encoding == "omgidl" && ch.message_encoding == "cdr")
    type = find_msg_type(types, schema);
  if (!type)
    result.warnings.push_back(
        "channel '" + ch.topic + "': schema '" + schema + "' (" +
        (s == reader.schemas().end() ? std::string("none") : s->second.encoding) + ", " +
        ch.message_encoding +
        ") is the message type of no component: exported as raw bytes (data_hex; a component "
        "library's type is decoded when the library is given with --plugin)");
  return type;
}

// A job and a CsvFile in `result` for every channel; file names are made unique with the channel id.
Jobs plan_jobs(const record::McapReader& reader, const MsgTypes& types, const std::string& dir,
               ExportResult& result) {
  Jobs jobs;
  std::set<std::string> names;
  for (const auto& [id, ch] : reader.channels()) {
    ChannelJob& job = jobs[id];
    job.type = decoder_of(reader, ch, types, result);
    if (job.type) job.storage = job.type->make_slot(job.type);
    std::string name = csv_file_name(ch.topic);
    if (!names.insert(name).second) name = csv_file_name(ch.topic + "_" + std::to_string(id));
    names.insert(name);
    CsvFile f;
    f.topic = ch.topic;
    f.path = (std::filesystem::path(dir) / name).string();
    f.decoded = job.type != nullptr;
    job.file = result.files.size();
    result.files.push_back(f);
  }
  return jobs;
}

// Pass 1: the columns of every typed channel (sequences vary in length between messages).
void collect_columns(record::McapReader& reader, Jobs& jobs, ReadProgress& progress) {
  auto cursor = reader.messages();
  while (const record::Message* m = cursor.next()) {
    progress.tick();
    auto it = jobs.find(m->channel_id);
    if (it == jobs.end() || !it->second.type) continue;
    ChannelJob& job = it->second;
    if (!job.type->decode_cdr(m->data, m->size, job.storage->data)) continue;
    job.type->flatten(job.storage->data, &job.columns, learn_number, learn_text);
  }
  // A typed channel without messages still gets the columns of its type's fixed fields (those of a
  // default message), so a reader of the CSV sees what the channel would carry.
  for (auto& [id, job] : jobs)
    if (job.type && job.columns.names.empty()) {
      const auto blank = job.type->make_slot(job.type);
      job.type->flatten(blank->data, &job.columns, learn_number, learn_text);
    }
}

// Creates every file and writes its header line; false with `error` set at the first that fails.
bool open_files(Jobs& jobs, const ExportResult& result, std::string& error) {
  for (auto& [id, job] : jobs) {
    const CsvFile& f = result.files[job.file];
    job.out.open(f.path, std::ios::binary | std::ios::trunc);
    if (!job.out) {
      error = f.path + ": cannot write";
      return false;
    }
    job.out << "log_time_s";
    if (job.type)
      for (const auto& n : job.columns.names) job.out << ',' << csv_cell(n);
    else
      job.out << ",data_hex";
    job.out << '\n';
  }
  return true;
}

// One message's row: its log time, then its cells (or its bytes in hex for untyped channels).
void write_row(const record::Message& m, ChannelJob& job, CsvFile& f) {
  const std::string t = number_text(static_cast<double>(m.log_time) * 1e-9);
  if (!job.type) {
    job.out << t << ',' << hex(m.data, m.size) << '\n';
    ++f.rows;
    return;
  }
  if (!job.type->decode_cdr(m.data, m.size, job.storage->data)) {
    ++f.undecodable;
    return;
  }
  Row row{&job.columns, std::vector<std::string>(job.columns.names.size())};
  job.type->flatten(job.storage->data, &row, put_number, put_text);
  job.out << t;
  for (const auto& c : row.cells) job.out << ',' << c;
  job.out << '\n';
  ++f.rows;
}

// Pass 2: the rows.
void write_rows(record::McapReader& reader, Jobs& jobs, ExportResult& result, ReadProgress& progress) {
  auto cursor = reader.messages();
  while (const record::Message* m = cursor.next()) {
    progress.tick();
    auto it = jobs.find(m->channel_id);
    if (it == jobs.end()) continue;
    write_row(*m, it->second, result.files[it->second.file]);
  }
}

// Closes every file, warning about channels with undecodable messages; false with `error` set at
// the first file whose writes failed.
bool close_files(Jobs& jobs, ExportResult& result, std::string& error) {
  for (auto& [id, job] : jobs) {
    const CsvFile& f = result.files[job.file];
    job.out.close();
    if (job.out.fail()) {
      error = f.path + ": write failed";
      return false;
    }
    if (f.undecodable > 0)
      result.warnings.push_back("channel '" + f.topic + "': " + std::to_string(f.undecodable) +
                                " messages did not decode as " + job.type->name + " and were skipped");
  }
  return true;
}

}  // namespace

std::string csv_file_name(const std::string& topic) {
  std::string s;
  for (char c : topic) {
    const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '.' || c == '_' || c == '-';
    s += safe ? c : '_';
  }
  if (s.empty() || s.front() == '.') s.insert(s.begin(), '_');
  return s + ".csv";
}

bool export_csv(record::McapReader& reader, const MsgTypes& types, const std::string& dir,
                ExportResult& result, std::string& error, bool tty_progress, std::FILE* err) {
  if (!make_output_dir(dir, error)) return false;
  Jobs jobs = plan_jobs(reader, types, dir, result);
  ReadProgress progress("export", 2 * reader.statistics().message_count, tty_progress, err);
  collect_columns(reader, jobs, progress);
  if (!open_files(jobs, result, error)) return false;
  write_rows(reader, jobs, result, progress);
  progress.finish();
  return close_files(jobs, result, error);
}

}  // namespace cohort::report
