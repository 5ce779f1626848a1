// `cohort metrics`: the formation metrics of a recorded run, and their two forms.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tools/report/formation_series.h"

namespace cohort::report {

struct MetricsSettings {
  double d_val = 1.2;       ///< the wanted distance to target or leader [m]
  double tolerance = 0.1;   ///< converged while |distance - d_val| <= this [m]
  double min_speed = 0.05;  ///< slower targets have no inner product [m/s]
};

struct RobotReport {
  int id = 0;
  std::string role;           ///< "tracker" (mode track), "follower" or "leader" (mode follow), at the end
  std::string mode;           ///< "track" or "follow", at the end
  std::optional<int> leader;  ///< leader followed at the end (mode follow)
  std::optional<double> final_distance;          ///< to target or leader [m]; null for the leader
  std::optional<double> final_facing_error_deg;  ///< [deg]
  std::optional<double> final_inner_product;
  double final_speed = 0;              ///< [m/s]
  std::optional<double> converged_at;  ///< from then on within tolerance of d_val [s]
};

struct FormationReport {
  double duration = 0;                         ///< last minus first log time [s]
  std::optional<std::uint32_t> collisions;     ///< contacts begun; null: nothing recorded them
  std::optional<double> min_pair_distance;     ///< over the run [m]; null with fewer than 2 robots
  std::vector<double> final_angular_gaps_deg;  ///< around the target at the end; empty if absent
  std::optional<double> det_first, det_last;   ///< det Sigma_merged [m^4]
  int det_robot = 0;                           ///< whose estimator's Sigma_merged (0: none)
  std::vector<RobotReport> robots;             ///< by id
  std::vector<msgs::ModeSwitch> switches;      ///< by time
  double d_val = 1.2;                          ///< [m]
  double tolerance = 0.1;                      ///< of converged_at [m]
  std::string states_topic, ball_topic;        ///< where the data came from
};

FormationReport formation_report(const RunData& run, const FormationSeries& series, const MetricsSettings& s);

/// "track" or "follow".
const char* mode_name(msgs::FormationMode m);
/// The report as one JSON object in a fixed shape for scripts (keys may be added, never renamed).
std::string report_json(const FormationReport& r);
/// The report as tables for people.
std::string report_table(const FormationReport& r);

}  // namespace cohort::report
