#include "tools/report/gnuplot_figures.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "tools/report/number_text.h"

extern char** environ;

namespace cohort::report {

namespace {

// A gnuplot single-quoted string: '' stands for one quote.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// "plot" clauses: one per robot file, columns chosen by `using`.
std::string robot_plots(const PlotData& d, const std::string& using_cols, const std::string& style) {
  std::string s;
  for (std::size_t i = 0; i < d.robots.size(); ++i) {
    const std::string id = std::to_string(d.robots[i]);
    s += (i ? ", " : "") + quoted("robot_" + id + ".dat") + " using " + using_cols + " with " + style +
         " ls " + std::to_string(i % 8 + 1) + " title " + quoted("robot " + id);
  }
  return s;
}

// Each figure once per terminal: the same body, two outputs.
void figure(std::string& script, const std::string& name, const std::string& body) {
  script += "\n# --- " + name + "\n";
  script += "set terminal svg size 900,650 dynamic enhanced font 'Sans,12' background rgb 'white'\n";
  script += "set output " + quoted(name + ".svg") + "\n" + body + "unset output\n";
  script += "set terminal pngcairo size 1200,866 enhanced font 'Sans,12' background rgb 'white'\n";
  script += "set output " + quoted(name + ".png") + "\n" + body + "unset output\n";
}

}  // namespace

std::vector<std::string> figure_names(const PlotData& d) {
  std::vector<std::string> names;
  if (!d.robots.empty()) names.push_back("xy_paths");
  if (d.distance) names.push_back("distance");
  if (d.merged) names.push_back("det_sigma_merged");
  if (d.distance) names.push_back("inner_product_facing");
  return names;
}

std::string gnuplot_script(const PlotData& d, double d_val, const std::string& title) {
  std::string s = "# Drawn by `cohort plot` from the .dat files beside this script: gnuplot " +
                  quoted("plot.gp") +
                  " redraws them.\nset encoding utf8\nset grid\nset key outside right top\n";
  const char* colours[8] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                            "#ff7f0e", "#17becf", "#8c564b", "#e377c2"};
  for (int i = 0; i < 8; ++i)
    s += "set style line " + std::to_string(i + 1) + " lc rgb '" + colours[i] + "' lw 2\n";
  s += "set style line 20 lc rgb '#000000' lw 1.5 dt 2\n";
  const std::string t = "set title " + quoted(title) + " noenhanced\n";
  const auto names = figure_names(d);
  auto has = [&](const char* n) {
    for (const auto& x : names)
      if (x == n) return true;
    return false;
  };

  if (has("xy_paths")) {
    std::string body = t +
                       "set xlabel 'x [m]'\nset ylabel 'y [m]'\nset size ratio -1\n"
                       "set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\nplot ";
    // Obstacles first, so the paths are drawn over them.
    if (d.obstacles > 0)
      body += "for [i=0:" + std::to_string(d.obstacles - 1) +
              "] 'obstacles.dat' index i using 1:2 with filledcurves closed fc rgb '#b0b0b0' fs solid 0.5 "
              "border lc rgb '#606060' title (i == 0 ? 'obstacles' : ''), ";
    body += robot_plots(d, "2:3", "lines");
    // Start (open circle) and end (filled circle) of each robot's path.
    for (std::size_t i = 0; i < d.robots.size(); ++i) {
      const std::string f = quoted("robot_" + std::to_string(d.robots[i]) + ".dat");
      const std::string ls = std::to_string(i % 8 + 1);
      body += ", " + f + " every ::0::0 using 2:3 with points ls " + ls + " pt 6 ps 1.5 notitle";
      const std::string last = std::to_string(d.rows[i] - 1);
      body += ", " + f + " every ::" + last + "::" + last + " using 2:3 with points ls " + ls +
              " pt 7 ps 1.5 notitle";
    }
    if (d.ball)  // a resting ball is one point: mark where it starts and ends
      body +=
          ", 'ball.dat' using 2:3 with lines ls 20 title 'ball', 'ball.dat' every ::0::0 using 2:3 with "
          "points "
          "lc rgb '#000000' pt 6 ps 2.5 notitle, 'ball.dat' using 2:3 every ::" +
          std::to_string(d.ball_rows - 1) + "::" + std::to_string(d.ball_rows - 1) +
          " with points lc rgb '#000000' pt 7 ps 2 notitle";
    body += "\nset size noratio\nset offsets 0, 0, 0, 0\n";
    figure(s, "xy_paths", body);
  }
  if (has("distance")) {
    figure(
        s, "distance",
        t + "set xlabel 'time [s]'\nset ylabel 'distance to target (track) or leader (follow) [m]'\nplot " +
            robot_plots(d, "1:5", "lines") + ", " + number_text(d_val) +
            " with lines ls 20 title 'D_{val}'\n");
  }
  if (has("det_sigma_merged")) {
    figure(s, "det_sigma_merged",
           t + "set xlabel 'time [s]'\nset ylabel 'det {/Symbol S}_{merged} [m^4]'\nset logscale y\nset "
               "format y "
               "'%.0e'\nplot 'merged_det.dat' using 1:2 with lines ls 1 title 'det {/Symbol S}_{merged}'\n"
               "unset logscale y\nset format y '%g'\n");
  }
  if (has("inner_product_facing")) {
    figure(s, "inner_product_facing",
           "set multiplot layout 2,1 title " + quoted(title) +
               " noenhanced\nset title 'inner product P~ . V~ (18d)'\nset xlabel ''\nset ylabel 'inner "
               "product'\n"
               "set yrange [-1.1:1.1]\nplot " +
               robot_plots(d, "1:7", "lines") +
               "\nset autoscale y\nset title 'facing error (18c)'\nset xlabel 'time [s]'\nset ylabel 'facing "
               "error [deg]'\nplot " +
               robot_plots(d, "1:6", "lines") + "\nunset multiplot\n");
  }
  return s;
}

bool run_gnuplot(const std::string& dir, const std::string& script_name, std::string& error) {
  // gnuplot reads the script relative to dir: posix_spawn has no chdir, so the script cds.
  const std::string cd = "cd " + quoted(dir) + "; load " + quoted(script_name);
  char* argv[] = {const_cast<char*>("gnuplot"), const_cast<char*>("-e"), const_cast<char*>(cd.c_str()),
                  nullptr};
  pid_t pid = 0;
  const int rc = ::posix_spawnp(&pid, "gnuplot", nullptr, nullptr, argv, environ);
  if (rc != 0) {
    error = std::string("cannot start gnuplot (") + std::strerror(rc) +
            "): install it (Debian: apt-get install gnuplot-nox)";
    return false;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) {
      error = "waiting for gnuplot failed";
      return false;
    }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    error = "gnuplot failed on " + dir + "/" + script_name + " (its messages are above)";
    return false;
  }
  return true;
}

}  // namespace cohort::report
