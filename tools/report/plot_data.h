// The data files `cohort plot` hands to gnuplot: plain whitespace-separated columns, one file per
// robot (so robots that come and go need no alignment), "nan" where a value is undefined (gnuplot
// leaves a gap there).
#pragma once

#include <string>
#include <vector>

#include "tools/report/formation_series.h"

namespace cohort::report {

/// What was written, for the script.
struct PlotData {
  std::vector<int> robots;        ///< ids with a file robot_<id>.dat
  std::vector<std::size_t> rows;  ///< data lines in each robot's file
  bool ball = false;              ///< ball.dat written (t x y)
  std::size_t ball_rows = 0;      ///< its data lines
  bool merged = false;            ///< merged_det.dat written (t det)
  bool distance = false;          ///< some robot has a distance sample
  bool inner_product = false;     ///< some robot has an inner product sample
  std::size_t obstacles = 0;      ///< outlines in obstacles.dat, one gnuplot index (data set) each
};

/// Column layout of robot_<id>.dat, as its header line names the columns.
inline constexpr const char* kRobotColumns =
    "t_s x_m y_m theta_rad distance_m facing_error_deg inner_product";

/// Writes the files into dir; false with `error` when a file cannot be written.
bool write_plot_data(const FormationSeries& s, const std::string& dir, PlotData& out, std::string& error);

/// Writes obstacles.dat: the closed outline (x y per line) of every disc (a 48-gon) and box of
/// `run`, separated by two blank lines so gnuplot can fill each as its own data set; writes nothing
/// when the run has no obstacles.
bool write_obstacle_data(const RunData& run, const std::string& dir, PlotData& out, std::string& error);

}  // namespace cohort::report
