// No heap allocation inside a solve: this executable replaces the global operator new and counts
// the allocations made while solve() runs (exact and finite-difference, 3 and 30 robots).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "components/nmpfc/controller.h"

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
void* allocate(std::size_t n) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* allocate_aligned(std::size_t n, std::size_t a) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t size = (n + a - 1) / a * a;
  if (void* p = std::aligned_alloc(a, size ? size : a)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t n) {
  return allocate(n);
}
void* operator new[](std::size_t n) {
  return allocate(n);
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  return std::malloc(n ? n : 1);
}
void* operator new(std::size_t n, std::align_val_t a) {
  return allocate_aligned(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return allocate_aligned(n, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}

using namespace cohort::nmpfc;

namespace {
Problem team_problem(int robots, CostMode mode) {
  Problem p;
  p.mode = mode;
  p.pose = Pose{-3, 0.2, 0.1};
  p.previous = BodyCmd{0.5, 0.1, 0};
  p.center = TargetState{Vec2(0, 0), Vec2(0.3, 0.1)};
  for (int j = 0; j + 1 < robots; ++j)
    p.mates[p.n_mates++] = Mate{Vec2(-3 + 0.7 * (j % 6), -2 + 0.8 * (j / 6)), Vec2(0.1, 0)};
  p.obstacles[p.n_obstacles++] = DiscObstacle{{-2, 1}, 0.4};
  return p;
}
}  // namespace

TEST(NmpfcAllocation, TheCounterSeesAllocations) {
  counting = true;
  allocations = 0;
  auto* v = new std::vector<int>(100);
  counting = false;
  delete v;
  EXPECT_GE(allocations.load(), 2);
}

TEST(NmpfcAllocation, NoneInsideASolve) {
  for (int robots : {3, 30})
    for (Gradient g : {Gradient::Exact, Gradient::CentralDifference})
      for (CostMode mode : {CostMode::Track, CostMode::Follow}) {
        Config c;
        c.gradient = g;
        c.cost.merge = robots == 3 ? Merge::Information : Merge::Intersection;
        const Problem p = team_problem(robots, mode);
        const Controls start = hold(p.previous, c.cost.nc);
        double trace[101];
        solve(c, p, start, trace);  // warm-up
        counting = true;
        allocations = 0;
        const Solution s = solve(c, p, start, trace);
        counting = false;
        EXPECT_EQ(allocations.load(), 0) << robots << " robots, gradient " << static_cast<int>(g);
        EXPECT_GT(s.stats.iterations, 0);
      }
}
