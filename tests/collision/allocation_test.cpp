// The per-frame DistanceMonitor never allocates after warm-up: the allocation counter linked into
// this program counts allocations while a hot loop runs.
#include <gtest/gtest.h>

#include <random>

#include "support/allocation_counter.hpp"
#include "veer/collision/distance_monitor.hpp"
#include "veer/perception/convex_hull.hpp"
#include "veer/robot/baxter.hpp"

namespace veer::collision {
namespace {

TEST(Allocation, MonitorHotPathDoesNotAllocate) {
  const auto robot = robot::baxter_arm(robot::BaxterArm::kLeft, robot::BaxterCollision::kDetailed, 0.02);
  DistanceMonitor monitor(robot.chain, robot.collision);
  std::mt19937 rng(1);
  std::normal_distribution<double> g(0.0, 1.0);
  perception::ObstacleSet set;
  set.status = perception::FrameStatus::kOk;
  for (int k = 0; k < 3; ++k) {
    std::vector<Eigen::Vector3d> points;
    for (int i = 0; i < 200; ++i) {
      points.push_back(Eigen::Vector3d(0.7, 0.3 * k, 0.1) +
                       0.15 * Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized());
    }
    auto hull = perception::convex_hull(points);
    const Eigen::Vector3d c = hull.centroid();
    set.obstacles.push_back({std::move(hull), c, Eigen::AlignedBox3d(c, c), 0, 0, 0});
  }
  std::vector<double> q(7, 0.1);
  std::vector<double> cutoff(robot.chain.link_count(), 0.05);
  monitor.set_obstacles(set);
  (void)monitor.measure(q);  // warm-up
  double sink = 0.0;
  {
    test::ExpectNoAllocation guard("the hot loop");
    for (int i = 0; i < 200; ++i) {
      q[i % 7] += 0.01;
      monitor.set_obstacles(set);
      sink += monitor.measure(q).distance;
      MeasureRequest request;
      request.per_link = true;
      request.link_cutoff_m = cutoff;
      request.obstacle_margin_m = 0.01;
      sink += monitor.measure(q, request).link_distance[5];
    }
  }
  EXPECT_TRUE(std::isfinite(sink));
  // The counter works: a vector allocates.
  const long probe = test::allocation_count();
  auto* v = new std::vector<double>(10);
  EXPECT_GT(test::allocation_count(), probe);
  delete v;
}

}  // namespace
}  // namespace veer::collision
