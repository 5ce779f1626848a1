// `cohort metrics FILE [--json] [--d-val M]`
#include <iostream>
#include <memory>

#include "framework/cli/commands.h"
#include "framework/record/open_or_report.h"
#include "tools/report/formation_report.h"
#include "tools/report/read_progress.h"
#include "tools/report/report_cli.h"

namespace cohort::report {

void add_metrics_command(CLI::App& app, int& exit_code) {
  struct Opts {
    std::string file;
    bool json = false;
    MetricsSettings settings;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("metrics", "Formation metrics of a recorded run");
  sub->add_option("FILE", o->file, "MCAP recording")->required();
  sub->add_flag("--json", o->json, "one JSON object on stdout, for scripts (fixed shape)");
  sub->add_option("--d-val", o->settings.d_val, "wanted distance to target or leader D_val [m]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option("--tolerance", o->settings.tolerance, "converged while within this of D_val [m]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->callback([o, &exit_code] {
    record::McapReader reader;
    if (!record::open_or_report(o->file, reader, "metrics")) {
      exit_code = kBadInput;
      return;
    }
    const std::size_t issues = reader.issues().size();
    const RunData run = load_run(reader, ReadProgress::stderr_is_tty(), stderr);
    record::report_issues(reader, issues);
    for (const auto& w : run.warnings) std::fprintf(stderr, "warning: %s: %s\n", o->file.c_str(), w.c_str());
    const FormationReport r =
        formation_report(run, formation_series(run, o->settings.min_speed), o->settings);
    std::cout << (o->json ? report_json(r) : report_table(r)) << std::flush;
    exit_code = kOk;
  });
}

}  // namespace cohort::report
