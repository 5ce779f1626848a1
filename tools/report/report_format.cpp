// The two forms of a FormationReport: JSON for scripts, tables for people.
#include <cstdio>

#include "framework/core/serialize.h"
#include "tools/report/formation_report.h"
#include "tools/report/number_text.h"

namespace cohort::report {

namespace {

std::string opt(const std::optional<double>& v) {
  return v ? json_number(*v) : "null";
}
std::string opt(const std::optional<int>& v) {
  return v ? std::to_string(*v) : "null";
}
std::string quoted(std::string_view s) {
  std::string out;
  append_json_string(out, s);
  return out;
}

std::string fixed(const std::optional<double>& v, int digits, const char* unit = "") {
  if (!v) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f%s", digits, *v, unit);
  return buf;
}
std::string sci(const std::optional<double>& v) {
  if (!v) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3e", *v);
  return buf;
}

}  // namespace

std::string report_json(const FormationReport& r) {
  std::string j = "{";
  j += "\"duration_s\": " + json_number(r.duration);
  j += ", \"collisions\": " + (r.collisions ? std::to_string(*r.collisions) : std::string("null"));
  j += ", \"min_pair_distance_m\": " + opt(r.min_pair_distance);
  j += ", \"final_angular_gaps_deg\": [";
  for (std::size_t i = 0; i < r.final_angular_gaps_deg.size(); ++i)
    j += (i ? ", " : "") + json_number(r.final_angular_gaps_deg[i]);
  j += "]";
  j += ", \"det_sigma_merged_first\": " + opt(r.det_first);
  j += ", \"det_sigma_merged_last\": " + opt(r.det_last);
  j += ", \"det_sigma_merged_robot\": " + opt(r.det_robot ? std::optional<int>(r.det_robot) : std::nullopt);
  j += ", \"d_val_m\": " + json_number(r.d_val);
  j += ", \"robots\": [";
  for (std::size_t i = 0; i < r.robots.size(); ++i) {
    const RobotReport& b = r.robots[i];
    j += i ? ", " : "";
    j += "{\"id\": " + std::to_string(b.id) + ", \"role\": " + quoted(b.role) +
         ", \"mode\": " + quoted(b.mode) + ", \"leader\": " + opt(b.leader) +
         ", \"final_distance_m\": " + opt(b.final_distance) +
         ", \"final_facing_error_deg\": " + opt(b.final_facing_error_deg) +
         ", \"final_inner_product\": " + opt(b.final_inner_product) +
         ", \"final_speed_mps\": " + json_number(b.final_speed) +
         ", \"converged_at_s\": " + opt(b.converged_at) + "}";
  }
  j += "], \"mode_switches\": [";
  for (std::size_t i = 0; i < r.switches.size(); ++i) {
    const msgs::ModeSwitch& m = r.switches[i];
    j += i ? ", " : "";
    j += "{\"t_s\": " + json_number(m.time) + ", \"robot\": " + std::to_string(m.robot_id) +
         ", \"from\": " + quoted(mode_name(m.from)) + ", \"to\": " + quoted(mode_name(m.to)) +
         ", \"leader\": " + std::to_string(m.leader_id) + ", \"reason\": " + quoted(m.reason.view()) + "}";
  }
  j += "], \"sources\": {\"states\": " + quoted(r.states_topic) + ", \"ball\": " + quoted(r.ball_topic) + "}";
  j += "}\n";
  return j;
}

std::string report_table(const FormationReport& r) {
  std::string s;
  char line[256];
  std::snprintf(line, sizeof line, "duration           %.3f s\n", r.duration);
  s += line;
  s += "collisions         " +
       (r.collisions ? std::to_string(*r.collisions) : std::string("- (not recorded)")) + "\n";
  s += "min pair distance  " + fixed(r.min_pair_distance, 3, " m") + "\n";
  s += "final gaps         ";
  if (r.final_angular_gaps_deg.empty()) s += "- (no target at the end)";
  for (double g : r.final_angular_gaps_deg) s += fixed(g, 1, " deg  ");
  s += "\n";
  s += "det Sigma_merged   first " + sci(r.det_first) + "  last " + sci(r.det_last) + " m^4";
  if (r.det_robot) s += " (estimator of robot " + std::to_string(r.det_robot) + ")";
  s += "\n\n";
  std::snprintf(line, sizeof line, "%-5s %-9s %-7s %-6s %10s %11s %8s %9s %13s\n", "robot", "role", "mode",
                "leader", "distance", "facing", "inner", "speed", "converged at");
  s += line;
  for (const RobotReport& b : r.robots) {
    std::snprintf(line, sizeof line, "%-5d %-9s %-7s %-6s %10s %11s %8s %9s %13s\n", b.id, b.role.c_str(),
                  b.mode.c_str(), b.leader ? std::to_string(*b.leader).c_str() : "-",
                  fixed(b.final_distance, 3, " m").c_str(),
                  fixed(b.final_facing_error_deg, 2, " deg").c_str(), fixed(b.final_inner_product, 3).c_str(),
                  fixed(b.final_speed, 3, " m/s").c_str(),
                  b.converged_at ? fixed(b.converged_at, 2, " s").c_str() : "never");
    s += line;
  }
  std::snprintf(line, sizeof line,
                "(distance and facing to the target in mode track, to the leader in follow; "
                "converged: within %.2f m of D_val %.2f m to the end)\n",
                r.tolerance, r.d_val);
  s += line;
  s += r.switches.empty() ? "\nmode switches      none\n" : "\nmode switches\n";
  for (const msgs::ModeSwitch& m : r.switches) {
    std::snprintf(line, sizeof line, "  %8.3f s  robot %d: %s -> %s, leader %d (%s)\n", m.time, m.robot_id,
                  mode_name(m.from), mode_name(m.to), m.leader_id, m.reason.str().c_str());
    s += line;
  }
  return s;
}

}  // namespace cohort::report
