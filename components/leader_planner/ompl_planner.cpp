#include "components/leader_planner/ompl_planner.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace cohort::planner {
namespace {

// A uniform sampler drawing from an RNG with a seed of our choosing.
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

P2 to_p2(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return {v->values[0], v->values[1]};
}

// Motions checked as one swept footprint.
class SweptDiscValidator : public ob::MotionValidator {
 public:
  SweptDiscValidator(const ob::SpaceInformationPtr& si, const ObstacleMap& map)
      : ob::MotionValidator(si), map_(map) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = map_.segment_free(to_p2(s1), to_p2(s2));
    ok ? ++valid_ : ++invalid_;
    return ok;
  }

  // s1 is valid by contract; bisect for the last free fraction of the motion.
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    const P2 a = to_p2(s1), b = to_p2(s2);
    if (map_.segment_free(a, b)) {
      ++valid_;
      return true;
    }
    ++invalid_;
    double lo = 0, hi = 1;
    for (int i = 0; i < 20; ++i) {
      const double mid = 0.5 * (lo + hi);
      (map_.segment_free(a, a + mid * (b - a)) ? lo : hi) = mid;
    }
    last_valid.second = lo;
    if (last_valid.first) si_->getStateSpace()->interpolate(s1, s2, lo, last_valid.first);
    return false;
  }

 private:
  const ObstacleMap& map_;
};

void silence_ompl() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::noOutputHandler(); });
}

}  // namespace

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::Straight: return "straight";
    case PlanStatus::Planned: return "planned";
    case PlanStatus::InvalidStart: return "invalid start";
    case PlanStatus::InvalidGoal: return "invalid goal";
    case PlanStatus::Failed: return "failed";
  }
  return "?";
}

std::uint32_t plan_seed(std::uint64_t seed, std::uint64_t k) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (k + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  const auto s = static_cast<std::uint32_t>(z ^ (z >> 32));
  return s ? s : 1u;
}

Polyline shortcut(const ObstacleMap& map, const Polyline& path) {
  if (path.size() <= 2) return path;
  Polyline out{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = path.size() - 1;
    while (j > i + 1 && !map.segment_free(path[i], path[j])) --j;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

Polyline tighten(const ObstacleMap& map, const Polyline& path, double piece, int rounds) {
  if (path.size() <= 2) return path;
  Polyline p{path.front()};
  for (std::size_t i = 1; i < path.size(); ++i) {
    const P2 a = path[i - 1], b = path[i];
    const int n = std::max(1, static_cast<int>(std::ceil(dist(a, b) / std::max(piece, 1e-3))));
    for (int k = 1; k <= n; ++k) p.push_back(a + (static_cast<double>(k) / n) * (b - a));
  }
  for (int r = 0; r < rounds; ++r) {
    bool moved = false;
    for (std::size_t i = 1; i + 1 < p.size(); ++i) {
      const P2 to = 0.5 * (p[i - 1] + p[i + 1]) - p[i];
      if (norm(to) < 1e-4) continue;
      for (double f : {1.0, 0.5, 0.25}) {
        const P2 q = p[i] + f * to;
        if (map.segment_free(p[i - 1], q) && map.segment_free(q, p[i + 1])) {
          p[i] = q;
          moved = true;
          break;
        }
      }
    }
    if (!moved) break;
  }
  return shortcut(map, p);
}

PlanResult plan_path(const ObstacleMap& map, const PlanRequest& req) {
  PlanResult res;
  if (!map.point_free(req.start)) {
    res.status = PlanStatus::InvalidStart;
    return res;
  }
  if (!map.point_free(req.goal)) {
    res.status = PlanStatus::InvalidGoal;
    return res;
  }
  if (map.segment_free(req.start, req.goal)) {
    res.status = PlanStatus::Straight;
    res.path = {req.start, req.goal};
    return res;
  }
  silence_ompl();

  const double pad = map.footprint();
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, std::min({req.bounds.min.x, req.start.x - pad, req.goal.x - pad}));
  bounds.setHigh(0, std::max({req.bounds.max.x, req.start.x + pad, req.goal.x + pad}));
  bounds.setLow(1, std::min({req.bounds.min.y, req.start.y - pad, req.goal.y - pad}));
  bounds.setHigh(1, std::max({req.bounds.max.y, req.start.y + pad, req.goal.y + pad}));
  space->setBounds(bounds);
  const std::uint32_t seed = req.seed ? req.seed : 1u;
  space->setStateSamplerAllocator([seed](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSampler>(s, seed);
  });

  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&map](const ob::State* s) { return map.point_free(to_p2(s)); });
  si->setMotionValidator(std::make_shared<SweptDiscValidator>(si, map));
  si->setup();

  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  start[0] = req.start.x;
  start[1] = req.start.y;
  goal[0] = req.goal.x;
  goal[1] = req.goal.y;
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal);

  auto rrt = std::make_shared<og::RRTConnect>(si);
  rrt->setNearestNeighbors<ompl::NearestNeighborsLinear>();
  if (req.range > 0) rrt->setRange(req.range);
  rrt->setProblemDefinition(pdef);
  rrt->setup();

  int iterations = 0;
  const int limit = std::max(1, req.max_iterations);
  const ob::PlannerTerminationCondition ptc([&iterations, limit] { return ++iterations > limit; });
  const ob::PlannerStatus status = rrt->solve(ptc);
  res.iterations = std::min(iterations, limit);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    res.status = PlanStatus::Failed;
    return res;
  }
  auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  Polyline raw;
  for (const ob::State* s : path->getStates()) raw.push_back(to_p2(s));
  res.path = tighten(map, shortcut(map, raw));
  res.status = PlanStatus::Planned;
  return res;
}

}  // namespace cohort::planner
