#include "framework/exec/pacer.h"

#include <thread>

namespace cohort {

double Pacer::wait(double sim_s) const {
  const auto d = due(sim_s);
  if (Clock::now() < d) std::this_thread::sleep_until(d);
  return std::chrono::duration<double>(Clock::now() - d).count();
}

}  // namespace cohort
