// Everything that configures one NMPFC solve: the cost (18)/(19) with its weights and
// horizons, the command limits, and the optimizer. Defaults are cohort's; the paper's values are
// marked, the decisions the paper leaves open are argued in components/nmpfc/README.md.
#pragma once

#include <string>

namespace cohort::nmpfc {

/// Longest prediction horizon Np (the paper: Np <= 7).
inline constexpr int kMaxHorizon = 7;
/// Most control moves Nc (the paper: Nc = 2).
inline constexpr int kMaxControls = kMaxHorizon;

/// Which cost the robot minimises.
enum class CostMode {
  Track,   ///< cost (18): converge on and follow the target
  Follow,  ///< cost (19): follow the leader robot in the target's absence
};

/// The heading compared with the target bearing in (18c)/(19b).
enum class Facing {
  Predicted,  ///< theta(k+i), which the turn-rate command changes (cohort's default)
  Current,    ///< theta(k) as printed: the term then has no gradient in the turn rate
};

/// The form of the mate and obstacle terms (18e-f)/(19d-e).
enum class Proximity {
  OneSided,  ///< max(1 - d/D, 0): only distances below D cost, as the text says (default)
  Literal,   ///< max(|1 - d/D|, 0) as printed: distances beyond D cost as well
};

/// How the team's covariances are merged in (18a).
enum class Merge {
  Information,   ///< Smith-Cheeseman information sum, as the paper (independent estimates)
  Intersection,  ///< covariance intersection with det-minimising weights (unknown correlation)
};

/// Where eq. 17 is evaluated in (18a).
enum class Uncertainty {
  /// At the predicted distance, but not nearer than D_val (cohort's default): beyond D_val the
  /// printed model; inside it a robot does not see better, so (18a) pulls no robot inside the
  /// circle that (18b) keeps it on.
  Outside,
  /// At the predicted distances, as printed: a nearer robot sees better, so (18a) also pulls each
  /// robot towards the target (3 lambda_a / D_val at D_val for a lone robot, normalised).
  Ranges,
  /// At D_val along each line of sight, whatever the distance: (18a) judges only how the lines of
  /// sight are arranged.
  Bearings,
};

/// Weights of the cost terms. lambda_0..lambda_5 are Table 1 of the paper.
struct Weights {
  double a = 300;    ///< (18a) merged covariance, per ideal determinant (scene.h); not in the paper
  double l0 = 505;   ///< (18b)/(19a) distance to target or leader [1/m]
  double l1 = 918;   ///< (18c)/(19b) facing [1/rad]
  double l2 = 297;   ///< (18d)/(19c) position relative to the velocity
  double l3 = 510;   ///< (18e)/(19d) mates
  double l4 = 500;   ///< (18f)/(19e) obstacles
  double l5 = 5.00;  ///< (18g)/(19f) change of control [s/m, s/rad]
  /// cohort's rest term: 1-norm of the robot's velocity relative to the target (or leader),
  /// along and across the line of sight, over the horizon [s/m]. Not in the paper: without it a
  /// robot that arrives with sideways speed circles the target at no cost. The target's velocity
  /// enters scaled by the still_speed ramp (CostSettings).
  double rest = 20;
  /// cohort's close zone, added to (18e-f)/(19d-e) inside d_close / d_close_o: the paper's
  /// "its weights change if the robot is too close". The linear potential alone pushes with
  /// lambda_3 / D_M = 340 per metre, less than the pull of (18b) (lambda_0 = 505), so a mate
  /// straight between robot and target would be pushed through. With this its slope is
  /// lambda_3 / D_M + close / d_close.
  double close = 2000;
  /// cohort's spread term: |mean of the team's unit bearings from the target|^2 per step, zero
  /// when the robots are evenly spread around it. Eq. 17 is symmetric under a half turn, so
  /// (18a) cannot tell a mate from one opposite it (0/60/120 deg is as good as 0/120/240 deg);
  /// this tells them apart. Acts across the line of sight only, and only around a still target:
  /// it is weighted by 1 minus the still_speed ramp of (18d), which places the robots around a
  /// moving one (Sim 4's P_val = 0, 0, 1 asks for 90/90/180 degrees). Not in the paper.
  double spread = 300;
  /// cohort's way-round push in Follow mode (side.h): a follower committed to a way round a
  /// moving leader pays -side * D_val * (its angle round the leader) per step, a constant
  /// sideways pull of this much at D_val, weighted like (19c) by the leader's speed; it leaves
  /// the flat maximum of (19c) and beats its uphill start, lambda_2 sin(30 deg) / D_val = 124
  /// at the commit angle. 0 = off. Not in the paper [1/m].
  double side = 250;
};

/// The cost function and the prediction.
struct CostSettings {
  Weights w;
  double d_val = 1.2;       ///< D_val: wanted distance to the target or leader [m]
  double d_m = 1.5;         ///< D_M: mates closer than this cost [m]
  double d_o = 1.5;         ///< D_O: obstacle edges closer than this cost [m]
  double d_close = 0.8;     ///< mates' centres closer than this cost Weights::close more [m]
  double d_close_o = 0.55;  ///< obstacle edges closer than this cost Weights::close more [m]
  /// In Track mode, a target closer than this costs Weights::close more, as a mate does inside
  /// d_close: mates crowding a full ring can push a robot through (18b) onto the ball (0 = none) [m].
  double d_close_t = 0.6;
  /// In Track mode around a still target, a disc whose near edge lies this much or more beyond
  /// the robot, seen from the target, costs nothing in (18f); nearer to the robot's distance it
  /// fades in linearly (0 = never fades) [m]. A robot of radius below this cannot touch such a
  /// disc without moving away from the target; on the ring, the disc pushed it sideways.
  double d_behind_o = 0.4;
  /// Walls closer than this cost lambda_4 (1 - d / d_wall), plus the close zone [m]. Shorter than
  /// D_O: the field's edge runs along every lane, and a follower 1.2 m ahead of or beside a leader
  /// 1.8 m from the wall sits 0.6-0.8 m from it (Real 3); at D_O = 1.5 m the wall pushes it out of
  /// its place and it stalls at the corners, at 0.8 m robot 3 needs 10.7 s to come round.
  double d_wall = 0.7;
  double p_val = 0;    ///< P_val in [-1, 1]: place relative to the target's (leader's) velocity
  int n1 = 1;          ///< N1: first predicted step that costs (> 0)
  int np = 7;          ///< Np: last predicted step (<= 7)
  int nc = 2;          ///< Nc: control moves; the last one is held to Np
  double T = 0.1;      ///< prediction step [s]
  double k1 = 0.01;    ///< K1 of eq. 17 (= Ka) [1]
  double k2 = 0.0012;  ///< K2 of eq. 17 (= Kb + Ka Kb) [m]
  double b_fc = 1.0;   ///< ball friction per step, eq. 7 (1 = constant velocity)
  /// (18d)/(19c) and the rest term's reference velocity ramp from 0 at still_speed to full at
  /// moving_speed: a static ball whose estimate jitters (noisy vision: ~0.1 m/s) stays static.
  double still_speed = 0.1;        ///< [m/s]
  double moving_speed = 0.3;       ///< [m/s]
  double cov_min_distance = 0.05;  ///< distance below which eq. 17 is held constant [m]
  double smoothing = 0;            ///< epsilon of |x| ~ sqrt(x^2 + eps^2) - eps; 0 = exact 1-norm
  Facing facing = Facing::Predicted;
  Proximity proximity = Proximity::OneSided;
  Merge merge = Merge::Information;
  Uncertainty uncertainty = Uncertainty::Outside;
};

/// Command limits; every command the library returns respects them.
struct Limits {
  double v_max = 1.5;       ///< translational speed |(v, vn)| [m/s] (1.5 simulation, 0.7 real robots)
  double w_max = 3.0;       ///< turn rate [rad/s]
  double a_max = 2.0;       ///< translational acceleration [m/s^2]
  double alpha_max = 12.0;  ///< angular acceleration [rad/s^2]
};

/// iRprop- with backtracking that keeps every iteration monotone (see rprop.h).
struct RpropParams {
  int iterations = 100;    ///< most iterations (the paper: 20); tol usually stops far earlier
  double eta_plus = 1.2;   ///< step growth while the gradient keeps its sign
  double eta_minus = 0.5;  ///< step shrink on a sign change or a rejected step
  double step0_v = 0.1;    ///< first step of the speed coordinates [m/s]
  double step0_w = 0.2;    ///< first step of the turn-rate coordinate [rad/s]
  double step_min = 1e-6;  ///< smallest step [m/s or rad/s]
  double tol = 1e-5;       ///< stop when every step is below this [m/s or rad/s]
  /// On a rejected step shrink only the coordinates whose gradient changed sign across it
  /// (default), or every coordinate that moved (plain global backtracking, which stalls when one
  /// coordinate sits on a 1-norm kink: all shrink together and the step is never accepted).
  bool shrink_all_on_reject = false;
};

/// The coordinates RPROP moves in.
enum class Coordinates {
  Body,    ///< U = (v, vn, w) as the paper
  Target,  ///< radial speed, tangential speed and turn rate relative to the line of sight
};

/// How the optimizer gets its gradient.
enum class Gradient {
  Exact,              ///< reverse-mode analytic gradient (default)
  CentralDifference,  ///< central differences on the same cost: the test oracle and baseline
};

/// One robot's whole controller configuration.
struct Config {
  CostSettings cost;
  Limits limits;
  RpropParams rprop;
  Coordinates coordinates = Coordinates::Target;
  Gradient gradient = Gradient::Exact;
  bool cull = true;  ///< skip mates and obstacles the robot cannot reach within D_M/D_O
  /// Deterministic symmetry breaking: a robot with a mate within D_M between itself and the
  /// target (nearer to it) takes an exactly zero tangential gradient as "pass on the left"
  /// (seen facing the target; clockwise about it). Needs Coordinates::Target.
  bool symmetry_break = true;
};

/// "" when the configuration is usable, otherwise a sentence naming the first bad value.
std::string validate(const Config& c);

}  // namespace cohort::nmpfc
