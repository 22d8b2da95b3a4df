// The report's productivity fields against closed forms: an undisturbed run travels its path once (ratios 1, no
// time stopped); a scripted stop is stopped for as long as it lasts; a scripted detour travels its known length.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "veer/io/scenario_file.hpp"
#include "veer/sim/closed_loop.hpp"
#include "veer/sim/follow_path_policy.hpp"

namespace veer::sim {
namespace {

// Baxter's left arm sweeping joint s0 over 1.3 rad, with nothing in the cell (the one obstacle waits 5 m away, out
// of the camera's view and the workspace) and a stiff plant (jerk limit 1e5 rad/s^3), so that the arm tracks its
// command within a fraction of a milliradian and the closed forms hold to that.
constexpr const char* kEmptyCell = R"(name: empty-cell
robot: baxter_left
start: [-0.75, -0.2, 0.0, 0.6, 0.0, 1.1, 0.0]
goal:  [0.55, -0.2, 0.0, 0.6, 0.0, 1.1, 0.0]
speed_scale: 0.3
max_jerk: 100000
camera: {position: [1.2, -0.6, 1.3], look_at: [0.5, 0.5, 0.1], rate: 30, noise: false}
workspace: {min: [-0.3, -0.6, -0.3], max: [1.4, 1.5, 1.1]}
static:
  - name: table
    box: {size: [1.0, 1.7, 0.05], position: [0.75, 0.35, -0.205]}
obstacles:
  - name: far_away
    sphere: {radius: 0.05, center: [-5.0, -5.0, 0.0]}
    motion: [{t: 0, offset: [0, 0, 0]}]
duration: 6
)";

Scenario empty_cell() { return io::parse_scenario(kEmptyCell, "empty-cell.yaml", "."); }

RunOptions quick() {
  RunOptions o;
  o.camera_width = 64;
  o.camera_height = 53;
  return o;
}

// A scripted policy: from t_stop until t_resume it asks for a protective stop, otherwise it follows.
class StopBetween final : public Policy {
 public:
  StopBetween(double t_stop, double t_resume) : t_stop_(t_stop), t_resume_(t_resume) {}
  Decision step(const PolicyInput& in) override {
    Decision d;
    if (in.t_s >= t_stop_ - 1e-9 && in.t_s < t_resume_ - 1e-9) {
      d.action = Action::kStop;
      d.speed_factor = 0.0;
    }
    return d;
  }

 private:
  double t_stop_;
  double t_resume_;
};

// A scripted policy: at its first step it switches to start -> detour -> goal.
class Detour final : public Policy {
 public:
  explicit Detour(Eigen::VectorXd via) : via_(std::move(via)) {}
  Decision step(const PolicyInput& in) override {
    Decision d;
    if (sent_) return d;
    sent_ = true;
    const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(in.q.data(), static_cast<Eigen::Index>(in.q.size()));
    d.action = Action::kNewPath;
    d.path.emplace(std::vector<Eigen::VectorXd>{q, via_, in.trajectory->path().back()});
    return d;
  }

 private:
  Eigen::VectorXd via_;
  bool sent_{false};
};

TEST(ReportProductivity, AnUndisturbedRunTravelsItsPathOnce) {
  const Scenario s = empty_cell();
  const RunResult r = run_closed_loop(s, *find_policy("none"), quick());
  ASSERT_TRUE(r.report.reached_goal);
  EXPECT_FALSE(r.report.collided);
  // The global path: s0 over 1.3 rad; its hand length is the same path sampled at 1 mrad.
  EXPECT_NEAR(r.report.planned_joint_path_length_rad, 1.3, 1e-12);
  EXPECT_GT(r.report.planned_hand_path_length_m, 0.5);
  EXPECT_NEAR(r.report.joint_path_length_ratio, 1.0, 1e-3);
  EXPECT_NEAR(r.report.hand_path_length_ratio, 1.0, 1e-3);
  EXPECT_NEAR(r.report.joint_path_length_rad, r.report.joint_path_length_ratio * 1.3, 1e-12);
  EXPECT_EQ(r.report.time_stopped_s, 0.0);
  EXPECT_EQ(r.report.escalations, 0);
  EXPECT_NEAR(r.report.time_ratio, 1.0, 0.01);
  // The JSON carries them.
  const std::string json = report_json(r.report);
  for (const char* field : {"\"time_stopped_s\"", "\"joint_path_length_ratio\"", "\"hand_path_length_ratio\"",
                            "\"escalations\"", "\"planned_hand_path_length_m\""}) {
    EXPECT_NE(json.find(field), std::string::npos) << field;
  }
}

TEST(ReportProductivity, AStopIsCountedForAsLongAsItHoldsAndAddsNoPath) {
  const Scenario s = empty_cell();
  const RunResult undisturbed = run_closed_loop(s, *find_policy("none"), quick());
  StopBetween policy(1.0, 3.0);
  const RunResult r = run_closed_loop(s, policy, *find_policy("none"), quick());
  ASSERT_TRUE(r.report.reached_goal);
  EXPECT_EQ(r.report.stops, 1);
  // Under the stop from the first stop command's arrival to the resume command's: both a command latency late.
  EXPECT_NEAR(r.report.time_stopped_s, 2.0, 1.5 / s.control_rate_hz);
  // Braking along the path and resuming on it: the same path, once (within the stiff plant's overshoot).
  EXPECT_NEAR(r.report.joint_path_length_ratio, 1.0, 2e-3);
  EXPECT_NEAR(r.report.hand_path_length_ratio, 1.0, 2e-3);
  // Braking at a and starting again at a lose v / a together, which the hold is shorter by: 2 s late.
  EXPECT_NEAR(r.report.time_to_goal - undisturbed.report.time_to_goal, 2.0, 2.5 / s.control_rate_hz);
}

TEST(ReportProductivity, ADetourTravelsItsOwnLength) {
  const Scenario s = empty_cell();
  Eigen::VectorXd via = s.waypoints.front();
  via[0] = -0.1;
  via[1] = 0.3;  // 0.65 rad along s0 and 0.5 rad along s1 from the start, then on to the goal
  Detour policy(via);
  const RunResult r = run_closed_loop(s, policy, *find_policy("none"), quick());
  ASSERT_TRUE(r.report.reached_goal);
  EXPECT_EQ(r.report.replans, 1);
  const double detour = (via - s.waypoints.front()).norm() + (s.goal() - via).norm();
  EXPECT_NEAR(r.report.joint_path_length_rad, detour, 2e-3);
  EXPECT_NEAR(r.report.joint_path_length_ratio, detour / 1.3, 2e-3);
  EXPECT_GT(r.report.hand_path_length_ratio, 1.0);
}

}  // namespace
}  // namespace veer::sim
