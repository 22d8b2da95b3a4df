#include "veer/sim/report.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>

#include "report_document.hpp"

namespace veer::sim {
namespace {

using nlohmann::json;

// NaN and infinities have no JSON spelling: null.
json number(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

json stats_json(const TimingStats& s) {
  return {{"samples", s.samples}, {"median", s.median}, {"p99", s.p99}, {"max", s.max}, {"mean", s.mean}};
}

json events_json(const std::vector<LatencyEvent>& events) {
  json out = json::array();
  for (const auto& e : events) {
    out.push_back({{"t_true_s", number(e.t_true_s)},
                   {"t_perceived_s", number(e.t_perceived_s)},
                   {"latency_s", number(e.latency_s())},
                   {"interrupted", e.interrupted}});
  }
  return out;
}

std::string fixed(double x, int digits) {
  if (std::isnan(x)) return "n/a";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << x;
  return s.str();
}

}  // namespace

TimingStats TimingStats::of_seconds(std::vector<double> seconds) {
  TimingStats s;
  s.samples = static_cast<int>(seconds.size());
  if (seconds.empty()) return s;
  std::sort(seconds.begin(), seconds.end());
  const auto n = seconds.size();
  const auto rank = [&](double p) {  // nearest rank: the smallest value with at least p of the samples <= it
    const auto i = static_cast<std::size_t>(std::ceil(p * static_cast<double>(n)));
    return seconds[std::clamp<std::size_t>(i, 1, n) - 1];
  };
  s.median = 1e3 * (n % 2 == 1 ? seconds[n / 2] : 0.5 * (seconds[n / 2 - 1] + seconds[n / 2]));
  s.p99 = 1e3 * rank(0.99);
  s.max = 1e3 * seconds.back();
  s.mean = 1e3 * std::accumulate(seconds.begin(), seconds.end(), 0.0) / static_cast<double>(n);
  return s;
}

nlohmann::json detail::report_document(const Report& r, const ReportJsonOptions& options) {
  json j;
  j["scenario"] = r.scenario;
  j["description"] = r.description;
  j["source"] = r.source;
  j["robot"] = r.robot;
  j["policy"] = r.policy;
  j["policy_summary"] = r.policy_summary;
  j["avoidance"] = r.avoidance;
  j["seed"] = r.seed;
  j["duration_s"] = r.duration_s;
  j["control_rate_hz"] = r.control_rate_hz;
  j["camera"] = {{"rate_hz", r.camera_rate_hz}, {"width", r.camera_width}, {"height", r.camera_height}};
  j["delay"] = r.delay;
  j["safe_distance"] = r.safe_distance;
  j["expect"] = {{"feasible", r.expect_feasible}, {"baseline_collides", r.expect_baseline_collides}};
  j["collided"] = r.collided;
  j["first_collision_s"] = number(r.first_collision_s);
  j["collision_time_s"] = r.collision_time_s;
  j["min_clearance"] = number(r.min_clearance);
  j["min_clearance_s"] = number(r.min_clearance_s);
  j["min_clearance_link"] = r.min_clearance_link;
  j["min_clearance_obstacle"] = r.min_clearance_obstacle;
  j["time_below_safe_s"] = r.time_below_safe_s;
  j["time_approaching_below_safe_s"] = r.time_approaching_below_safe_s;
  j["min_static_clearance"] = number(r.min_static_clearance);
  j["reached_goal"] = r.reached_goal;
  j["time_to_goal"] = number(r.time_to_goal);
  j["planned_time_to_goal"] = number(r.planned_time_to_goal);
  j["time_ratio"] = number(r.time_ratio);
  j["final_goal_distance"] = number(r.final_goal_distance);
  j["inexact_ground_truth"] = r.inexact_ground_truth;
  j["replans"] = r.replans;
  j["stops"] = r.stops;
  j["slowdowns"] = r.slowdowns;
  j["rejected_decisions"] = r.rejected_decisions;
  j["time_stopped_s"] = r.time_stopped_s;
  j["max_joint_acceleration_rad_s2"] = r.max_joint_acceleration_rad_s2;
  j["max_joint_jerk_rad_s3"] = r.max_joint_jerk_rad_s3;
  j["max_tracking_error_rad"] = r.max_tracking_error_rad;
  const avoidance::Separation& sp = r.separation_at_closest;
  j["separation_at_closest"] = {{"clearance_m", number(r.separation_clearance_m)},
                                {"obstacle_travel_m", sp.obstacle_travel_m},
                                {"reaction_travel_m", sp.reaction_travel_m},
                                {"stopping_m", sp.stopping_m},
                                {"intrusion_m", sp.intrusion_m},
                                {"total_m", sp.total_m},
                                {"reaction_time_s", sp.reaction_time_s},
                                {"stopping_time_s", sp.stopping_time_s}};
  j["predicted_collisions"] = r.predicted_collisions;
  j["escalations"] = r.escalations;
  j["joint_path_length_rad"] = r.joint_path_length_rad;
  j["hand_path_length_m"] = r.hand_path_length_m;
  j["planned_joint_path_length_rad"] = number(r.planned_joint_path_length_rad);
  j["planned_hand_path_length_m"] = number(r.planned_hand_path_length_m);
  j["joint_path_length_ratio"] = number(r.joint_path_length_ratio);
  j["hand_path_length_ratio"] = number(r.hand_path_length_ratio);
  j["frames"] = r.frames;
  j["frames_skipped"] = r.frames_skipped;
  j["frames_unusable"] = r.frames_unusable;
  j["frames_blind"] = r.frames_blind;
  j["frames_rejected"] = r.frames_rejected;
  j["max_blind_fraction"] = number(r.max_blind_fraction);
  j["max_obstacles"] = r.max_obstacles;
  j["appear_latency_s"] = number(r.appear_latency_s);
  j["clear_latency_s"] = number(r.clear_latency_s);
  j["appear_missed"] = r.appear_missed;
  j["clear_missed"] = r.clear_missed;
  json obstacles = json::array();
  for (const auto& o : r.obstacles) {
    obstacles.push_back({{"name", o.name}, {"appear", events_json(o.appear)}, {"clear", events_json(o.clear)}});
  }
  j["obstacles"] = obstacles;
  if (options.timing) {
    j["cycle_ms"] = stats_json(r.cycle_ms);
    j["cycle_cpu_ms"] = stats_json(r.cycle_cpu_ms);
    json stages = json::object();
    for (const auto& s : r.stages) stages[s.name] = stats_json(s.ms);
    j["stages_ms"] = stages;
    j["render_ms"] = stats_json(r.render_ms);
  }
  return j;
}

std::string report_json(const Report& r, const ReportJsonOptions& options) {
  return detail::report_document(r, options).dump(2);
}

std::string report_summary(const Report& r) {
  std::ostringstream s;
  s << r.scenario << ": policy " << r.policy;
  if (!r.avoidance) s << " (NO AVOIDANCE: baseline that only follows the path)";
  s << ", " << fixed(r.duration_s, 1) << " s simulated\n";
  s << "  collision:   ";
  if (r.collided) {
    s << "YES, first at " << fixed(r.first_collision_s, 2) << " s, " << fixed(r.collision_time_s, 2) << " s in contact";
  } else {
    s << "none";
  }
  s << "; min clearance " << fixed(r.min_clearance, 3) << " m";
  if (!r.min_clearance_link.empty()) s << " (" << r.min_clearance_link << " - " << r.min_clearance_obstacle << ")";
  s << ", safe distance " << fixed(r.safe_distance, 2) << " m\n";
  s << "  goal:        ";
  if (r.reached_goal) {
    s << "reached at " << fixed(r.time_to_goal, 2) << " s";
  } else {
    s << "not reached (" << fixed(r.final_goal_distance, 3) << " rad away at the end)";
  }
  s << ", planned " << fixed(r.planned_time_to_goal, 2) << " s; replans " << r.replans << ", stops " << r.stops
    << ", slowdowns " << r.slowdowns << "\n";
  s << "  productivity: time ratio " << fixed(r.time_ratio, 2) << ", stopped " << fixed(r.time_stopped_s, 2)
    << " s, path length ratio " << fixed(r.joint_path_length_ratio, 2) << " (joints) / "
    << fixed(r.hand_path_length_ratio, 2) << " (hand), escalations " << r.escalations << "\n";
  s << "  perception:  " << r.frames << " frames at " << r.camera_width << "x" << r.camera_height << ", appear latency "
    << fixed(r.appear_latency_s, 3) << " s, clear latency " << fixed(r.clear_latency_s, 3) << " s";
  if (r.appear_missed > 0) s << ", " << r.appear_missed << " visit(s) never seen";
  if (r.frames_blind > 0) s << ", " << r.frames_blind << " blind";
  if (r.frames_rejected > 0) s << ", " << r.frames_rejected << " rejected (timestamp)";
  s << "\n";
  s << "  cycle:       median " << fixed(r.cycle_ms.median, 2) << " ms, p99 " << fixed(r.cycle_ms.p99, 2) << " ms, max "
    << fixed(r.cycle_ms.max, 2) << " ms wall clock (depth image to decision); CPU time median "
    << fixed(r.cycle_cpu_ms.median, 2) << " ms, p99 " << fixed(r.cycle_cpu_ms.p99, 2) << " ms\n";
  return s.str();
}

}  // namespace veer::sim
