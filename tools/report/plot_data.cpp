#include "tools/report/plot_data.h"

#include <cmath>
#include <fstream>
#include <limits>

#include "tools/report/number_text.h"

namespace cohort::report {

namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// The value of a series at time t, where the series' samples are a subsequence of the robot's
// times walked in order; nan when the series has no sample then.
class Cursor {
 public:
  explicit Cursor(const metrics::Series& s) : s_(s) {}
  double at(double t) {
    while (i_ < s_.size() && s_.t[i_] < t) ++i_;
    return i_ < s_.size() && s_.t[i_] == t ? s_.v[i_] : kNan;
  }

 private:
  const metrics::Series& s_;
  std::size_t i_ = 0;
};

bool open(std::ofstream& f, const std::string& path, std::string& error) {
  f.open(path, std::ios::trunc);
  if (!f) error = path + ": cannot write";
  return static_cast<bool>(f);
}

}  // namespace

bool write_obstacle_data(const RunData& run, const std::string& dir, PlotData& out, std::string& error) {
  if (run.obstacles.discs.empty() && run.boxes.items.empty()) return true;
  std::ofstream f;
  if (!open(f, dir + "/obstacles.dat", error)) return false;
  f << "# obstacle outlines: x_m y_m, one closed polygon per data set\n";
  auto point = [&f](double x, double y) { f << number_text(x) << ' ' << number_text(y) << '\n'; };
  constexpr int kSides = 48;
  constexpr double kTwoPi = 6.28318530717958647692;
  for (const msgs::Disc& d : run.obstacles.discs) {
    for (int k = 0; k <= kSides; ++k) {
      const double a = kTwoPi * (k % kSides) / kSides;
      point(d.center.x + d.radius * std::cos(a), d.center.y + d.radius * std::sin(a));
    }
    f << "\n\n";
    ++out.obstacles;
  }
  for (const msgs::Box& b : run.boxes.items) {
    const double c = std::cos(b.theta), s = std::sin(b.theta);
    const double corner[5][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}, {1, 1}};
    for (const auto& k : corner) {
      const double u = 0.5 * b.size_x * k[0], v = 0.5 * b.size_y * k[1];
      point(b.center.x + c * u - s * v, b.center.y + s * u + c * v);
    }
    f << "\n\n";
    ++out.obstacles;
  }
  if (!f) error = dir + "/obstacles.dat: write failed";
  return static_cast<bool>(f);
}

bool write_plot_data(const FormationSeries& s, const std::string& dir, PlotData& out, std::string& error) {
  for (const RobotTrack& r : s.robots) {
    std::ofstream f;
    if (!open(f, dir + "/robot_" + std::to_string(r.id) + ".dat", error)) return false;
    f << "# robot " << r.id << ": " << kRobotColumns << "\n";
    Cursor d(r.distance), fe(r.facing_error), ip(r.inner_product);
    for (std::size_t i = 0; i < r.t.size(); ++i) {
      const double t = r.t[i];
      const double facing = fe.at(t);
      f << number_text(t) << ' ' << number_text(r.pose[i].x) << ' ' << number_text(r.pose[i].y) << ' '
        << number_text(r.pose[i].theta) << ' ' << number_text(d.at(t)) << ' ' << number_text(facing * kDeg)
        << ' ' << number_text(ip.at(t)) << '\n';
    }
    if (!f) {
      error = dir + "/robot_" + std::to_string(r.id) + ".dat: write failed";
      return false;
    }
    out.robots.push_back(r.id);
    out.rows.push_back(r.t.size());
    out.distance = out.distance || !r.distance.empty();
    out.inner_product = out.inner_product || !r.inner_product.empty();
  }
  if (!s.ball_path.empty()) {
    std::ofstream f;
    if (!open(f, dir + "/ball.dat", error)) return false;
    f << "# ball while present: t_s x_m y_m\n";
    for (const auto& b : s.ball_path)
      f << number_text(b.t) << ' ' << number_text(b.msg.x) << ' ' << number_text(b.msg.y) << '\n';
    out.ball = true;
    out.ball_rows = s.ball_path.size();
  }
  if (!s.merged_det.empty()) {
    std::ofstream f;
    if (!open(f, dir + "/merged_det.dat", error)) return false;
    f << "# det Sigma_merged of robot " << s.merged_robot << "'s estimator: t_s det_m4\n";
    for (std::size_t i = 0; i < s.merged_det.size(); ++i)
      f << number_text(s.merged_det.t[i]) << ' ' << number_text(s.merged_det.v[i]) << '\n';
    out.merged = true;
  }
  return true;
}

}  // namespace cohort::report
