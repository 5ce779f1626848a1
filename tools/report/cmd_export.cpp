// `cohort export FILE --format csv --out DIR`
#include <memory>

#include "framework/cli/commands.h"
#include "framework/record/open_or_report.h"
#include "tools/report/csv_export.h"
#include "tools/report/known_types.h"
#include "tools/report/read_progress.h"
#include "tools/report/report_cli.h"

namespace cohort::report {

void add_export_command(CLI::App& app, const Registry& registry, int& exit_code) {
  struct Opts {
    std::string file, format = "csv", out;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("export", "Export a recording's channels, one CSV per channel");
  sub->add_option("FILE", o->file, "MCAP recording")->required();
  sub->add_option("--format", o->format, "output format")
      ->check(CLI::IsMember({"csv"}))
      ->capture_default_str();
  sub->add_option("--out", o->out, "directory for the files (created if missing)")->required();
  sub->callback([o, &registry, &exit_code] {
    record::McapReader reader;
    if (!record::open_or_report(o->file, reader, "export")) {
      exit_code = kBadInput;
      return;
    }
    const std::size_t issues = reader.issues().size();
    ExportResult result;
    std::string error;
    const bool ok = export_csv(reader, registry.message_types(), o->out, result, error,
                               ReadProgress::stderr_is_tty(), stderr);
    record::report_issues(reader, issues);
    for (const auto& w : result.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    if (!ok) {
      std::fprintf(stderr, "cohort export: error: %s\n", error.c_str());
      exit_code = kFailure;
      return;
    }
    std::uint64_t rows = 0;
    for (const auto& f : result.files) rows += f.rows;
    std::fprintf(stderr, "exported %llu messages on %zu channels to %s\n",
                 static_cast<unsigned long long>(rows), result.files.size(), o->out.c_str());
    exit_code = kOk;
  });
}

}  // namespace cohort::report
