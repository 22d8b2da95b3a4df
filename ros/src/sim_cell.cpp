// The simulated cell behind veer_sim_node (see sim_cell.hpp).
#include "sim_cell.hpp"

#include <chrono>
#include <cstdlib>
#include <span>
#include <thread>

#include "messages.hpp"
#include "veer/io/scenario_file.hpp"
#include "veer/robot/collision_model.hpp"
#include "veer/robot/forward_kinematics.hpp"
#include "veer/sim/closed_loop.hpp"
#include "veer/sim/default_scenario.hpp"
#include "veer/sim/depth_camera_sim.hpp"
#include "veer/sim/prepare_scenario.hpp"

namespace veer::rosnode {
namespace {

sim::Scenario load(const SimParams& p) {
  sim::Scenario s = p.scenario.empty() ? io::parse_scenario(sim::default_scenario_yaml(),
                                                            std::string(sim::default_scenario_source()), ".")
                                       : io::read_scenario_file(p.scenario);
  if (p.duration_s > 0.0) s.duration_s = p.duration_s;
  return sim::prepare_scenario(std::move(s));
}

sim::ScenarioCamera rendered(const sim::Scenario& s, const SimParams& p) {
  sim::ScenarioCamera c = s.camera;
  if (p.width > 0 && p.height > 0) {
    c.width = p.width;
    c.height = p.height;
  }
  return c;
}

template <typename Enum>
std::optional<Enum> parse_enum(const std::string& text, int count) {
  for (int i = 0; i < count; ++i) {
    if (text == avoidance::to_string(static_cast<Enum>(i))) return static_cast<Enum>(i);
  }
  return std::nullopt;
}

sim::Decision stop(avoidance::Reason reason) {
  avoidance::Decision d;
  d.action = avoidance::Action::kStop;
  d.reason = reason;
  d.speed_factor = 0.0;
  return sim::Decision(std::move(d));
}

// The controller's answer as the decision the simulated arm executes: the action and its numbers from the
// diagnostics, a new path from the command's points.
sim::Decision decode(const SimAnswer& a, const std::vector<std::string>& names) {
  const auto action = parse_enum<avoidance::Action>(a.diagnostics.value("action"), 4);
  const auto reason = parse_enum<avoidance::Reason>(a.diagnostics.value("reason"),
                                                    static_cast<int>(avoidance::Reason::kDeadlineOverrun) + 1);
  if (!action || !reason) return stop(avoidance::Reason::kInvalidState);
  avoidance::Decision d;
  d.action = *action;
  d.reason = *reason;
  d.speed_factor = std::strtod(a.diagnostics.value("speed_factor").c_str(), nullptr);
  d.path_speed_scale = std::strtod(a.diagnostics.value("path_speed_scale").c_str(), nullptr);
  if (d.action == avoidance::Action::kNewPath) {
    if (a.command.joint_names != names || a.command.points.empty()) return stop(avoidance::Reason::kInvalidState);
    std::vector<Eigen::VectorXd> waypoints;
    for (const auto& p : a.command.points) {
      if (p.positions.size() != names.size()) return stop(avoidance::Reason::kInvalidState);
      waypoints.push_back(
          Eigen::Map<const Eigen::VectorXd>(p.positions.data(), static_cast<Eigen::Index>(names.size())));
    }
    d.path.emplace(std::move(waypoints));
  }
  return sim::Decision(std::move(d));
}

// The closed loop's policy: every step goes over the link to the controller and back.
class LinkPolicy final : public sim::Policy {
 public:
  LinkPolicy(const sim::Scenario& s, const sim::ScenarioCamera& camera, CellLink& link)
      : sc_(s),
        model_(camera.model()),
        X_WC_(camera.pose()),
        render_(model_, camera.noise),
        link_(link),
        names_(s.robot.chain.dof_names()),
        poses_(s.robot.chain) {}

  sim::Decision step(const sim::PolicyInput& in) override {
    if (in.new_frame) render_frame(in);  // before the step's instant: the stamp is the capture time
    if (!started_) {                     // the clock starts with the first step, after the loop's set-up
      started_ = true;
      connected_ = link_.connect();
      start_ = std::chrono::steady_clock::now();
      t0_s_ = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count() - in.t_s;
    }
    // Sleep, then spin the last 0.3 ms: a frame's stamp is its step's instant, so waking late would count as
    // latency of the controller.
    const auto due =
        start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(in.t_s));
    std::this_thread::sleep_until(due - std::chrono::microseconds(300));
    while (std::chrono::steady_clock::now() < due) {
    }
    if (!connected_) {
      ++timeouts;
      return stop(avoidance::Reason::kStaleData);
    }
    const plain::Time stamp = plain::Time::from_seconds(t0_s_ + in.t_s);
    plain::JointState js;
    js.header.stamp = stamp;
    js.name = names_;
    js.position.assign(in.q.begin(), in.q.end());
    js.velocity.assign(in.qdot.begin(), in.qdot.end());
    // The joint state and, at a camera step, the frame of the same instant: veer_node steps on the state, then on
    // the frame at that state; the answer to the frame supersedes the answer to the state.
    std::optional<SimAnswer> answer;
    if (in.new_frame) {
      image_msg_.header.stamp = info_msg_.header.stamp = stamp;
      answer = link_.state_and_frame(js, image_msg_, info_msg_);
    } else {
      answer = link_.state(js);
    }
    if (!answer) {
      ++timeouts;
      return stop(avoidance::Reason::kStaleData);
    }
    return decode(*answer, names_);
  }

  int timeouts{0};

 private:
  // Renders the true scene (static shapes, obstacles and the arm at q) as the camera sees it and sends it.
  void render_frame(const sim::PolicyInput& in) {
    sc_.scene.shapes_at(in.t_s, shapes_);
    robot::forward_kinematics(sc_.robot.chain, in.q, poses_);
    for (const auto& shape : robot::placed_shapes(sc_.robot.collision, poses_)) shapes_.push_back(shape);
    render_.render(shapes_, X_WC_, sim::frame_seed(sc_.seed, frame_index_++), image_);
    image_msg_ = to_image_msg(image_);
    info_msg_ = to_camera_info_msg(model_);
  }

  const sim::Scenario& sc_;
  perception::CameraModel model_;
  Eigen::Isometry3d X_WC_;
  sim::DepthCameraSim render_;
  CellLink& link_;
  std::vector<std::string> names_;
  robot::LinkPoses poses_;
  bool started_{false};
  bool connected_{false};
  std::chrono::steady_clock::time_point start_;
  double t0_s_{0.0};  // ROS time (the system clock) of t = 0
  std::vector<geometry::PlacedShape> shapes_;
  perception::DepthImage image_;
  plain::Image image_msg_;
  plain::CameraInfo info_msg_;
  std::uint64_t frame_index_{0};
};

}  // namespace

struct SimulatedCell::Impl {
  explicit Impl(const SimParams& p) : params(p), scenario(load(p)), camera(rendered(scenario, p)) {
    info.joint_names = scenario.robot.chain.dof_names();
    const Eigen::VectorXd& q0 = scenario.waypoints.front();
    info.start.assign(q0.data(), q0.data() + q0.size());
    info.camera_pose = to_transform_msg(camera.pose());
    info.camera_info = to_camera_info_msg(camera.model());
    info.task.joint_names = info.joint_names;
    for (const auto& w : scenario.waypoints) info.task.points.push_back({{w.data(), w.data() + w.size()}, {}, 0.0});
    info.duration_s = scenario.duration_s;
  }
  SimParams params;
  sim::Scenario scenario;
  sim::ScenarioCamera camera;
  CellInfo info;
};

SimulatedCell::SimulatedCell(const SimParams& params) : impl_(std::make_unique<Impl>(params)) {}
SimulatedCell::~SimulatedCell() = default;

const CellInfo& SimulatedCell::info() const { return impl_->info; }

std::string SimulatedCell::run(CellLink& link, int& timeouts, bool& collided, bool& reached_goal) {
  LinkPolicy policy(impl_->scenario, impl_->camera, link);
  const sim::PolicyInfo label{"ros", "veer_node over ROS", true, nullptr};
  sim::RunOptions options;
  options.record_replay = false;
  options.camera_width = impl_->camera.width;
  options.camera_height = impl_->camera.height;
  const sim::RunResult result = sim::run_closed_loop(impl_->scenario, policy, label, options);
  timeouts = policy.timeouts;
  collided = result.report.collided;
  reached_goal = result.report.reached_goal;
  return sim::report_json(result.report) + "\n";
}

}  // namespace veer::rosnode
