#include "global_replan.hpp"

#include <chrono>
#include <utility>

namespace veer::avoidance::detail {

perception::ObstacleSet copy_obstacles(const perception::ObstacleSet& set) {
  perception::ObstacleSet copy;
  copy.timestamp_s = set.timestamp_s;
  copy.resolution_m = set.resolution_m;
  copy.hull_margin_m = set.hull_margin_m;
  copy.status = set.status;
  copy.blind_fraction = set.blind_fraction;
  copy.obstacles = set.obstacles;
  copy.voxels = set.voxels;
  return copy;
}

// Everything the worker reads and writes, owned by the re-plan so that it outlives the thread.
struct GlobalReplan::Work {
  Work(const robot::RobotDescriptionPtr& robot, const perception::ObstacleSet& statics,
       const perception::ObstacleSet& seen, const planning::JointBounds& bounds, const planning::PlannerOptions& o)
      : obstacles(copy_obstacles(seen)), checker(robot, copy_obstacles(statics)), planner(bounds, o) {}
  perception::ObstacleSet obstacles;
  ObstacleChecker checker;
  planning::LocalPlanner planner;
};

GlobalReplan::GlobalReplan(const robot::RobotDescriptionPtr& robot, const perception::ObstacleSet& static_scene,
                           const perception::ObstacleSet& obstacles, const planning::JointBounds& bounds,
                           const planning::PlannerOptions& options, GlobalReplanRequest request)
    : request_(std::move(request)), work_(std::make_unique<Work>(robot, static_scene, obstacles, bounds, options)) {
  result_ = std::async(std::launch::async, [work = work_.get(), r = request_]() {
    CheckRequest check;
    check.obstacles = &work->obstacles;
    check.dynamic_clearance_m = r.clearance_m;
    check.obstacle_margin_m = r.obstacle_margin_m;
    check.static_clearance_m = r.static_clearance_m;
    check.use_octree = r.use_octree;
    check.max_checks = r.max_checks;
    const ObstacleQuery query = work->checker.query(check);
    return work->planner.plan(r.start, r.goal, query, query, r.seed);
  });
}

GlobalReplan::~GlobalReplan() {
  if (result_.valid()) result_.wait();
}

bool GlobalReplan::ready() const {
  return result_.valid() && result_.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

planning::PlanResult GlobalReplan::take() { return result_.get(); }

}  // namespace veer::avoidance::detail
