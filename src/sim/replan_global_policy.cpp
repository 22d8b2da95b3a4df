// The `replan_global` baseline: halt when the path ahead is predicted to collide, re-plan the whole path from
// scratch (OMPL RRT-Connect against the current octree via FCL), resume.
#include "replan_global_policy.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "veer/avoidance/controller.hpp"
#include "veer/avoidance/joint_bounds.hpp"
#include "veer/avoidance/obstacle_checker.hpp"
#include "veer/avoidance/static_obstacles.hpp"
#include "veer/collision/octree_checker.hpp"
#include "veer/planning/local_planner.hpp"
#include "veer/robot/collision_model.hpp"
#include "veer/robot/forward_kinematics.hpp"
#include "veer/sim/avoidance_policy.hpp"
#include "veer/sim/scenario.hpp"

namespace veer::sim {
namespace {

using avoidance::Reason;

// Joint speed (rad/s, every joint) below which the arm counts as halted: a plan from here starts where the arm
// still is when it takes effect (a command latency later), well within kPathStartTolerance.
constexpr double kAtRest = 1e-3;
// Below the static clearance of its ends, a new path may keep this much less (m), so that an arm near the table
// can still leave it.
constexpr double kStaticSlack = 1e-3;

Decision stop(Decision d, Reason reason) {
  d.action = Action::kStop;
  d.reason = reason;
  d.speed_factor = 0.0;
  d.path.reset();
  return d;
}

std::vector<geometry::PlacedShape> static_shapes(const Scenario& s) {
  std::vector<geometry::PlacedShape> shapes;
  s.scene.static_shapes(shapes);
  return shapes;
}

// MoveIt's state validity and discrete motion validation: the link shapes grown by `inflation` against the
// frame's occupied voxels (FCL), and the static scene at `static_required`, states every `resolution` rad.
class VoxelChecker final : public planning::StateChecker, public planning::MotionChecker {
 public:
  VoxelChecker(const robot::RobotDescriptionPtr& robot, const collision::OctreeChecker& octree,
               avoidance::ObstacleChecker& statics, const planning::JointBounds& bounds, double inflation,
               double static_required, double resolution)
      : robot_(robot),
        octree_(octree),
        statics_(statics),
        bounds_(bounds),
        inflation_(inflation),
        static_required_(static_required),
        resolution_(resolution),
        poses_(robot->chain()),
        X_WS_(robot->collision().shapes.size()) {}

  [[nodiscard]] bool is_valid(const Eigen::Ref<const Eigen::VectorXd>& q) const override {
    if (!q.allFinite() || (q.array() < bounds_.lower.array()).any() || (q.array() > bounds_.upper.array()).any()) {
      return false;
    }
    return voxels_clear(q) && (static_required_ < 0.0 || statics_.static_clearance(q) >= static_required_);
  }
  [[nodiscard]] double clearance(const Eigen::Ref<const Eigen::VectorXd>& q) const override {
    if (!place(q)) return -std::numeric_limits<double>::infinity();
    double c = statics_.static_clearance(q);
    for (std::size_t k = 0; k < X_WS_.size(); ++k) c = std::min(c, octree_.distance(static_cast<int>(k), X_WS_[k]));
    return c;
  }
  [[nodiscard]] bool is_motion_valid(const Eigen::Ref<const Eigen::VectorXd>& a,
                                     const Eigen::Ref<const Eigen::VectorXd>& b) const override {
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / resolution_)));
    for (int i = 0; i <= n; ++i) {
      if (!is_valid(a + (b - a) * (static_cast<double>(i) / n))) return false;
    }
    return true;
  }
  /// Only the voxels (the path-ahead check: the static scene does not move).
  [[nodiscard]] bool voxels_clear(const Eigen::Ref<const Eigen::VectorXd>& q) const {
    return place(q) && !octree_.collide(X_WS_, inflation_).hit;
  }

 private:
  bool place(const Eigen::Ref<const Eigen::VectorXd>& q) const {
    const Eigen::VectorXd v = q;
    if (robot::forward_kinematics(robot_->chain(),
                                  std::span<const double>(v.data(), static_cast<std::size_t>(v.size())),
                                  poses_) != robot::KinematicsStatus::kOk) {
      return false;
    }
    return robot::shape_poses(robot_->collision(), poses_, X_WS_) == robot::KinematicsStatus::kOk;
  }

  const robot::RobotDescriptionPtr& robot_;
  const collision::OctreeChecker& octree_;
  avoidance::ObstacleChecker& statics_;
  const planning::JointBounds& bounds_;
  double inflation_;
  double static_required_;  // < 0: the static scene is not checked
  double resolution_;
  mutable robot::LinkPoses poses_;
  mutable std::vector<Eigen::Isometry3d> X_WS_;
};

planning::PlannerOptions planner_options() {
  planning::PlannerOptions o;
  o.planner = "RRTConnect";
  o.max_iterations = ReplanGlobalPolicy::kPlanIterations;
  o.wall_clock_budget = false;
  o.shortcut_attempts = ReplanGlobalPolicy::kShortcutAttempts;
  return o;
}

}  // namespace

struct ReplanGlobalPolicy::State {
  explicit State(const Scenario& s)
      : config(scenario_controller_config(s)),
        robot(robot::RobotDescription::make(s.robot, "replan_global policy")),
        octree(robot),
        statics(robot, avoidance::static_obstacle_set(static_shapes(s))),
        bounds(avoidance::joint_bounds(s.robot.chain, "replan_global policy")),
        planner(bounds, planner_options()),
        goal(s.goal()),
        inflation(s.safe_distance),
        resolution(kSegmentFraction * (bounds.upper - bounds.lower).norm()) {}

  avoidance::ControllerConfig config;
  robot::RobotDescriptionPtr robot;
  collision::OctreeChecker octree;
  avoidance::ObstacleChecker statics;
  planning::JointBounds bounds;
  planning::LocalPlanner planner;
  Eigen::VectorXd goal;
  double inflation;   // m, the link shapes' growth against the voxels: the safe distance
  double resolution;  // rad, state spacing of edges and of the path-ahead check
  const perception::ObstacleSet* seen{nullptr};
  std::uint64_t seen_frame{0};
  bool halted{false};              // the path ahead was blocked: brake, then plan
  double next_plan_s{0.0};         // no plan before this time (after a failed one)
  std::uint32_t plans{0};          // plans so far (each gets its own seed)
  std::uint64_t checked_path{0};   // id of the path the newest frame was checked against (0: none)
  std::uint64_t checked_frame{0};  // the frame it was checked against
};

ReplanGlobalPolicy::ReplanGlobalPolicy(const Scenario& scenario) : state_(std::make_unique<State>(scenario)) {}
ReplanGlobalPolicy::~ReplanGlobalPolicy() = default;

Decision ReplanGlobalPolicy::step(const PolicyInput& in) {
  State& st = *state_;
  const avoidance::ControllerConfig& config = st.config;
  Decision d;
  const auto dof = static_cast<std::size_t>(st.goal.size());
  const auto finite = [](double v) { return std::isfinite(v); };
  if (in.q.size() != dof || in.qdot.size() != dof || !std::all_of(in.q.begin(), in.q.end(), finite) ||
      !std::all_of(in.qdot.begin(), in.qdot.end(), finite)) {
    return stop(std::move(d), Reason::kInvalidState);
  }
  if (in.obstacles == nullptr) return stop(std::move(d), Reason::kNoObstacleData);
  const bool new_frame = in.new_frame || in.obstacles != st.seen || in.obstacles->frame_id() != st.seen_frame;
  if (new_frame) {
    st.seen = in.obstacles;
    st.seen_frame = in.obstacles->frame_id();
  }
  const perception::ObstacleSet& set = *st.seen;
  if (!perception::usable(set.status)) return stop(std::move(d), Reason::kUnusableFrame);
  if (!(in.t_s - set.timestamp_s <= config.camera_latency_s + config.stale_timeout_s)) {
    return stop(std::move(d), Reason::kStaleData);
  }
  const double t_step = avoidance::steady_seconds();
  if (new_frame) st.octree.set_octree(set.voxels.empty() ? nullptr : set.octree());
  const Eigen::Map<const Eigen::VectorXd> q(in.q.data(), static_cast<Eigen::Index>(dof));

  if (!st.halted) {
    // The rest of the path against each frame once (a new path is checked against the frame it was planned on).
    const planning::JointPath& path = in.trajectory->path();
    if (st.checked_path == path.id() && st.checked_frame == st.seen_frame) return d;  // follow
    st.checked_path = path.id();
    st.checked_frame = st.seen_frame;
    const VoxelChecker voxels(st.robot, st.octree, st.statics, st.bounds, st.inflation - kCheckSlack, -1.0,
                              st.resolution);
    const double s_here = std::clamp(in.trajectory->path_state_at(in.t_s).s, 0.0, path.length());
    d.path_checked = true;
    for (double s = s_here;; s = std::min(path.length(), s + st.resolution)) {
      if (!voxels.voxels_clear(path.at(s))) {
        d.predicted = avoidance::PredictedCollision{path.position_at(s), s, s - s_here, -1, -1};
        st.halted = true;
        break;
      }
      if (s >= path.length()) break;
    }
    d.times.path_check_s = avoidance::steady_seconds() - t_step;
    d.times.total_s = d.times.path_check_s;
    if (!st.halted) return d;  // follow
    return stop(std::move(d), Reason::kNoLocalPath);
  }

  // Halted: brake to rest, then plan the whole path again from there (and again after the replan delay).
  const bool at_rest = std::all_of(in.qdot.begin(), in.qdot.end(), [](double v) { return std::abs(v) < kAtRest; });
  if (!at_rest || in.t_s < st.next_plan_s) return stop(std::move(d), Reason::kNoLocalPath);
  const double static_required =
      std::max(0.0, std::min({config.static_clearance_m, st.statics.static_clearance(q) - kStaticSlack,
                              st.statics.static_clearance(st.goal) - kStaticSlack}));
  const VoxelChecker checker(st.robot, st.octree, st.statics, st.bounds, st.inflation, static_required, st.resolution);
  d.replan_attempted = true;
  const planning::PlanResult plan = st.planner.plan(q, st.goal, checker, checker, config.seed + st.plans++);
  d.times.replan_s = plan.total_time_s;
  d.times.total_s = avoidance::steady_seconds() - t_step;
  if (plan.status != planning::PlanStatus::kSolved || !plan.path) {
    st.next_plan_s = in.t_s + kReplanDelay_s;
    return stop(std::move(d), Reason::kNoLocalPath);
  }
  std::vector<Eigen::VectorXd> waypoints = plan.path->waypoints();
  waypoints.front() = q;
  d.path.emplace(std::move(waypoints));
  d.action = Action::kNewPath;
  d.reason = Reason::kReplanned;
  d.speed_factor = 1.0;
  st.halted = false;
  st.checked_path = d.path->id();  // planned against this frame
  st.checked_frame = st.seen_frame;
  return d;
}

}  // namespace veer::sim
