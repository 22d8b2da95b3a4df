// veer replay-bag: runs the avoidance node offline on a recorded bag (rosbag C++ API, no roscore) and compares its
// decisions with the ones recorded live (the node's diagnostics in the bag).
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
#include "veer/error.hpp"

namespace veer::cli {
namespace {

struct ReplayBagOptions {
  std::string bag;
  std::string report;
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

void run(const ReplayBagOptions& o, Context& context) {
  const std::vector<rosnode::BagMessage> messages = rosnode::read_bag(o.bag);
  rosnode::NodeParams params;
  params.scenario = o.scenario;
  params.controller_config = o.controller_config;
  rosnode::AvoidanceNode node(params);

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
      if (diag->name == "veer: avoidance") add(live, seen_live, decided(*diag), diag->header.stamp);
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
                     {"differences", differences}};
    std::ofstream out(o.report);
    out << j.dump(2) << "\n";
    if (!out) throw InputError(o.report + ": cannot write file");
  }
  if (live.empty()) throw InputError(o.bag + ": no decisions of veer_node (diagnostics) recorded");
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
  cmd->add_option("--scenario", o->scenario,
                  "The node's ~scenario parameter: a scenario file, or 'builtin' for the default demo");
  cmd->add_option("--controller-config", o->controller_config, "The node's ~controller_config parameter");
  cmd->add_option("--base-frame", o->base_frame, "The node's ~base_frame parameter (default base)");
  cmd->callback([o, &context] { run(*o, context); });
}

}  // namespace veer::cli
