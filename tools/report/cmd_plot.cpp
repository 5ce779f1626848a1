// `cohort plot FILE --out DIR`
#include <filesystem>
#include <fstream>
#include <memory>

#include "framework/cli/commands.h"
#include "framework/record/open_or_report.h"
#include "tools/report/gnuplot_figures.h"
#include "tools/report/plot_data.h"
#include "tools/report/read_progress.h"
#include "tools/report/report_cli.h"

namespace cohort::report {

namespace {

int plot(const std::string& file, const std::string& dir, double d_val) {
  record::McapReader reader;
  if (!record::open_or_report(file, reader, "plot")) return kBadInput;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    std::fprintf(stderr, "cohort plot: error: %s: cannot create the output directory\n", dir.c_str());
    return kFailure;
  }
  const std::size_t issues = reader.issues().size();
  const RunData run = load_run(reader, ReadProgress::stderr_is_tty(), stderr);
  record::report_issues(reader, issues);
  for (const auto& w : run.warnings) std::fprintf(stderr, "warning: %s: %s\n", file.c_str(), w.c_str());
  const FormationSeries series = formation_series(run);

  PlotData data;
  std::string error;
  if (!write_plot_data(series, dir, data, error) || !write_obstacle_data(run, dir, data, error)) {
    std::fprintf(stderr, "cohort plot: error: %s\n", error.c_str());
    return kFailure;
  }
  const auto names = figure_names(data);
  if (names.empty()) {
    std::fprintf(stderr, "cohort plot: error: %s: no TeamStates channel, nothing to plot\n", file.c_str());
    return kBadInput;
  }
  if (!data.merged)
    std::fprintf(stderr, "warning: %s: no MergedCovariance messages: no det Sigma figure\n", file.c_str());
  {
    std::ofstream gp(dir + "/plot.gp", std::ios::trunc);
    gp << gnuplot_script(data, d_val, std::filesystem::path(file).filename().string());
    if (!gp) {
      std::fprintf(stderr, "cohort plot: error: %s/plot.gp: cannot write\n", dir.c_str());
      return kFailure;
    }
  }
  std::fprintf(stderr, "drawing %zu figures with gnuplot...\n", names.size());
  if (!run_gnuplot(dir, "plot.gp", error)) {
    std::fprintf(stderr, "cohort plot: error: %s\n", error.c_str());
    return kFailure;
  }
  for (const auto& n : names)
    for (const char* ext : {".svg", ".png"}) {
      const std::string p = dir + "/" + n + ext;
      if (!std::filesystem::exists(p) || std::filesystem::file_size(p) == 0) {
        std::fprintf(stderr, "cohort plot: error: gnuplot did not write %s\n", p.c_str());
        return kFailure;
      }
    }
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  std::fprintf(stderr, "wrote %s (.svg and .png) to %s\n", list.c_str(), dir.c_str());
  return kOk;
}

}  // namespace

void add_plot_command(CLI::App& app, int& exit_code) {
  struct Opts {
    std::string file, out;
    double d_val = 1.2;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub =
      app.add_subcommand("plot", "Draw the paper's figures of a recorded run (SVG and PNG, gnuplot)");
  sub->add_option("FILE", o->file, "MCAP recording")->required();
  sub->add_option("--out", o->out, "directory for the figures and their data (created if missing)")
      ->required();
  sub->add_option("--d-val", o->d_val, "reference line on the distance figure [m]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->callback([o, &exit_code] { exit_code = plot(o->file, o->out, o->d_val); });
}

}  // namespace cohort::report
