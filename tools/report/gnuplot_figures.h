// The paper's figures as a gnuplot script over the files of plot_data.h, and running gnuplot.
#pragma once

#include <string>
#include <vector>

#include "tools/report/plot_data.h"

namespace cohort::report {

/// Names of the figures the script draws for `data` (each as NAME.svg and NAME.png): xy_paths,
/// distance, det_sigma_merged, inner_product_facing; figures without data are left out.
std::vector<std::string> figure_names(const PlotData& data);

/// A gnuplot script drawing figure_names(data) from the data files in the current directory;
/// d_val [m] is drawn as a reference line on the distance figure.
std::string gnuplot_script(const PlotData& data, double d_val, const std::string& title);

/// Runs `gnuplot script_name` in dir. False with `error` when gnuplot is missing or fails (its
/// own messages go to stderr).
bool run_gnuplot(const std::string& dir, const std::string& script_name, std::string& error);

}  // namespace cohort::report
