// veer replay-bag: runs the avoidance node offline on a recorded bag (rosbag C++ API, no roscore) and compares its
// decisions with the ones recorded live (the node's diagnostics in the bag); --html writes the replayed frames as
// the replay page of `veer simulate --html`.
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>
#include <variant>
#include <vector>

#include "avoidance_node.hpp"
#include "bag_reader.hpp"
#include "cli_support.hpp"
#include "replay_html.hpp"
#include "veer/error.hpp"
#include "veer/io/scenario_file.hpp"
#include "veer/sim/default_scenario.hpp"
#include "veer/sim/prepare_scenario.hpp"
#include "veer/sim/replay.hpp"

namespace veer::cli {
namespace {

struct ReplayBagOptions {
  std::string bag;
  std::string report;
  std::string html;
  std::string scenario{"builtin"};
  std::string controller_config;
  std::string base_frame{"base"};
};

// One decision: which input it answered, when, and what it said.
struct Decided {
  std::string trigger;
  double stamp_s{0.0};
  std::string action;
  std::string reason;
  std::string speed_factor;
};

using Key = std::tuple<std::string, std::uint32_t, std::uint32_t, int>;  // trigger, stamp, n-th under that stamp

Decided decided(const rosnode::plain::Diagnostics& d) {
  return {d.value("trigger"), d.header.stamp.seconds(), d.value("action"), d.value("reason"), d.value("speed_factor")};
}

// The replay page of the replayed frames: the scenario's static shapes and camera, the arm and the hulls of each
// frame step with its decision; the summary holds what a bag tells (no ground truth: those fields are null).
void write_html(const ReplayBagOptions& o, std::vector<sim::ReplayFrame> frames, int width, int height) {
  sim::Scenario scenario = sim::prepare_scenario(
      o.scenario == "builtin"
          ? io::parse_scenario(sim::default_scenario_yaml(), std::string(sim::default_scenario_source()), ".")
          : io::read_scenario_file(o.scenario));
  const double t0 = frames.empty() ? 0.0 : frames.front().t_s;
  sim::Report report;
  report.scenario = scenario.name;
  report.description = "replayed from " + o.bag;
  report.source = o.bag;
  report.robot = scenario.robot.chain.name();
  report.policy = "veer_node";
  report.policy_summary = "veer_node's controller, replayed offline on the bag";
  report.avoidance = true;
  report.safe_distance = scenario.safe_distance;
  report.camera_width = width;
  report.camera_height = height;
  report.frames = static_cast<int>(frames.size());
  for (auto& f : frames) {
    f.t_s -= t0;  // the page's clock starts at the first frame
    if (f.decision == sim::Action::kNewPath) ++report.replans;
    if (f.decision == sim::Action::kStop) ++report.stops;
  }
  report.duration_s = frames.empty() ? 0.0 : frames.back().t_s;
  if (report.duration_s > 0.0) report.camera_rate_hz = (frames.size() - 1) / report.duration_s;
  std::ofstream out(o.html, std::ios::binary);
  out << render_replay_html(sim::replay_json(scenario, report, frames));
  out.close();
  if (!out) throw InputError(o.html + ": cannot write file");
  std::cout << "replay: " << o.html << " (" << frames.size() << " frames)\n";
}

void run(const ReplayBagOptions& o, Context& context) {
  const std::vector<rosnode::BagMessage> messages = rosnode::read_bag(o.bag);
  rosnode::NodeParams params;
  params.scenario = o.scenario;
  params.controller_config = o.controller_config;
  rosnode::AvoidanceNode node(params);
  std::vector<sim::ReplayFrame> frames;
  if (!o.html.empty()) node.record_replay(&frames);
  int width = 0, height = 0;
  std::vector<std::string> live_frame_actions;  // the live decisions on frames, in the bag's order

  std::map<std::string, rosnode::plain::Transform> poses;  // child frame -> base <- child
  std::map<Key, Decided> live, replayed;
  std::map<std::pair<std::string, std::pair<std::uint32_t, std::uint32_t>>, int> seen_live, seen_replayed;
  const auto add = [](std::map<Key, Decided>& to, auto& seen, const Decided& d, const rosnode::plain::Time& t) {
    const int n = seen[{d.trigger, {t.sec, t.nsec}}]++;
    to[{d.trigger, t.sec, t.nsec, n}] = d;
  };
  int problems = 0;
  std::string first_problem;
  const auto problem = [&](const std::string& topic, const std::string& text) {
    if (text.empty()) return;
    if (problems++ == 0) first_problem = topic + ": " + text;
  };
  for (const auto& m : messages) {
    if (const auto* tf = std::get_if<rosnode::BagTransform>(&m.message)) {
      if (tf->parent == o.base_frame) poses[tf->child] = tf->transform;
    } else if (const auto* info = std::get_if<rosnode::plain::CameraInfo>(&m.message)) {
      problem(m.topic, node.on_camera_info(*info));
    } else if (const auto* image = std::get_if<rosnode::plain::Image>(&m.message)) {
      const auto pose = poses.find(image->header.frame_id);
      if (pose == poses.end()) {
        problem(m.topic, "no transform " + o.base_frame + " <- '" + image->header.frame_id + "' in the bag");
        continue;
      }
      rosnode::StepAnswer a;
      width = static_cast<int>(image->width);
      height = static_cast<int>(image->height);
      problem(m.topic, node.on_depth_image(*image, pose->second, a));
      add(replayed, seen_replayed, decided(a.diagnostics), a.diagnostics.header.stamp);
    } else if (const auto* cloud = std::get_if<rosnode::plain::PointCloud2>(&m.message)) {
      const auto pose = poses.find(cloud->header.frame_id);
      if (pose == poses.end()) {
        problem(m.topic, "no transform " + o.base_frame + " <- '" + cloud->header.frame_id + "' in the bag");
        continue;
      }
      rosnode::StepAnswer a;
      problem(m.topic, node.on_point_cloud(*cloud, pose->second, a));
      add(replayed, seen_replayed, decided(a.diagnostics), a.diagnostics.header.stamp);
    } else if (const auto* js = std::get_if<rosnode::plain::JointState>(&m.message)) {
      rosnode::StepAnswer a;
      problem(m.topic, node.on_joint_state(*js, a));
      add(replayed, seen_replayed, decided(a.diagnostics), a.diagnostics.header.stamp);
    } else if (const auto* traj = std::get_if<rosnode::plain::JointTrajectory>(&m.message)) {
      if (m.topic.find("command") == std::string::npos) problem(m.topic, node.on_task(*traj));
    } else if (const auto* diag = std::get_if<rosnode::plain::Diagnostics>(&m.message)) {
      if (diag->name != "veer: avoidance") continue;
      add(live, seen_live, decided(*diag), diag->header.stamp);
      if (diag->value("trigger") == "frame") live_frame_actions.push_back(diag->value("action"));
    }
  }

  int matching = 0;
  std::vector<std::string> differences;
  std::map<std::string, int> actions;
  for (const auto& [key, d] : live) {
    ++actions[d.action];
    const auto r = replayed.find(key);
    if (r != replayed.end() && r->second.action == d.action && r->second.reason == d.reason &&
        r->second.speed_factor == d.speed_factor) {
      ++matching;
    } else if (differences.size() < 10) {
      differences.push_back(d.trigger + " at " + std::to_string(d.stamp_s) + ": live " + d.action + " (" + d.reason +
                            "), replay " +
                            (r == replayed.end() ? "none" : r->second.action + " (" + r->second.reason + ")"));
    }
  }
  std::cout << "replay-bag " << o.bag << ": " << live.size() << " live decisions, " << replayed.size() << " replayed, "
            << matching << " identical (action, reason, speed factor); " << problems << " input problems"
            << (first_problem.empty() ? "" : " (first: " + first_problem + ")") << "\n";
  for (const auto& [action, n] : actions) std::cout << "  " << action << ": " << n << "\n";
  for (const auto& d : differences) std::cout << "  differs: " << d << "\n";
  if (!o.report.empty()) {
    nlohmann::json j{{"bag", o.bag},
                     {"live_decisions", live.size()},
                     {"replayed_decisions", replayed.size()},
                     {"identical", matching},
                     {"input_problems", problems},
                     {"actions", actions},
                     {"live_frame_decisions", live_frame_actions},
                     {"differences", differences}};
    std::ofstream out(o.report);
    out << j.dump(2) << "\n";
    if (!out) throw InputError(o.report + ": cannot write file");
  }
  if (live.empty()) throw InputError(o.bag + ": no decisions of veer_node (diagnostics) recorded");
  if (!o.html.empty()) write_html(o, std::move(frames), width, height);
  if (matching != static_cast<int>(live.size()) || replayed.size() != live.size()) context.exit_code = kFailure;
}

}  // namespace

void register_replay_bag(CLI::App& app, Context& context) {
  auto* cmd = app.add_subcommand(
      "replay-bag",
      "Runs veer_node's controller offline on a recorded bag (no roscore) and compares its decisions with the ones "
      "recorded live; exit code 1 when one differs");
  auto o = std::make_shared<ReplayBagOptions>();
  cmd->add_option("bag", o->bag, "Bag with the node's inputs and its diagnostics (e.g. from veer_sim_node ~bag)")
      ->required();
  cmd->add_option("--report", o->report, "Write the comparison (JSON) to this file");
  cmd->add_option("--html", o->html,
                  "Write the replayed frames (arm, hulls, closest pair, decision) as a self-contained HTML replay");
  cmd->add_option("--scenario", o->scenario,
                  "The node's ~scenario parameter: a scenario file, or 'builtin' for the default demo");
  cmd->add_option("--controller-config", o->controller_config, "The node's ~controller_config parameter");
  cmd->add_option("--base-frame", o->base_frame, "The node's ~base_frame parameter (default base)");
  cmd->callback([o, &context] { run(*o, context); });
}

}  // namespace veer::cli
