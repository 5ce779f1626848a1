#include "components/leader_planner/silent_robots.h"

namespace cohort::planner {

void hear(std::vector<HeardRobot>& robots, std::int32_t id, double stamp, P2 position, P2 velocity,
          double now) {
  for (HeardRobot& r : robots) {
    if (r.id != id) continue;
    if (stamp > r.stamp) {
      r.stamp = stamp;
      r.heard = now;
      r.position = position;
      r.velocity = velocity;
    }
    return;
  }
  robots.push_back({id, stamp, now, position, velocity});
}

std::vector<SilentReach> silent_reaches(const std::vector<HeardRobot>& robots, std::int32_t self, double now,
                                        double silent_after, double coast) {
  std::vector<SilentReach> out;
  for (const HeardRobot& r : robots)
    if (r.id != self && now - r.heard >= silent_after) out.push_back({r.position, coast * norm(r.velocity)});
  return out;
}

}  // namespace cohort::planner
