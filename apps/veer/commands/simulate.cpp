// veer simulate: closed-loop runs of a scenario (or a suite of them) with a report, a terminal summary and an HTML
// replay.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "replay_html.hpp"
#include "veer/error.hpp"
#include "veer/io/scenario_file.hpp"
#include "veer/sim/closed_loop.hpp"
#include "veer/sim/default_scenario.hpp"
#include "veer/sim/policy.hpp"
#include "veer/sim/prepare_scenario.hpp"

namespace veer::cli {
namespace {

struct SimulateOptions {
  std::string scenario;
  std::string report;
  std::string html;
  std::string policy;
  std::string suite;
  std::string resolution;
  double duration{0.0};
  bool no_timing{false};
};

std::string policy_list() {
  std::string s;
  for (const auto& p : sim::policies()) {
    s += std::string("\n  ") + p.name + ": " + p.summary + (p.avoids ? " [avoids: yes]" : "");
  }
  return s;
}

const sim::PolicyInfo& choose_policy(const std::string& name) {
  if (name.empty()) {
    if (const sim::PolicyInfo* p = sim::default_policy()) return *p;
    throw UsageError(
        "no avoidance controller is built into this veer yet; run the baseline without avoidance explicitly with "
        "--policy none");
  }
  if (const sim::PolicyInfo* p = sim::find_policy(name)) return *p;
  std::string known;
  for (const auto& p : sim::policies()) known += std::string(known.empty() ? "" : ", ") + p.name;
  throw UsageError("--policy: unknown policy '" + name + "' (known: " + known + ")");
}

// "WxH" -> (W, H), both in [16, 4096].
std::pair<int, int> parse_resolution(const std::string& text) {
  int w = 0, h = 0;
  char x = 0, rest = 0;
  std::istringstream in(text);
  if (!(in >> w >> x >> h) || x != 'x' || (in >> rest) || w < 16 || h < 16 || w > 4096 || h > 4096) {
    throw UsageError("--resolution: expected WIDTHxHEIGHT with 16..4096 pixels each, got '" + text + "'");
  }
  return {w, h};
}

void write_file(const std::string& path, const std::string& text) {
  const std::filesystem::path p(path);
  if (p.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(p.parent_path(), ec);
  }
  std::ofstream out(p, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw InputError(path + ": cannot write file");
}

sim::Scenario load(const std::string& path, double duration) {
  sim::Scenario s =
      path.empty() ? io::parse_scenario(sim::default_scenario_yaml(), std::string(sim::default_scenario_source()), ".")
                   : io::read_scenario_file(path);
  if (duration > 0.0) s.duration_s = duration;
  return sim::prepare_scenario(std::move(s));
}

// A one-line progress bar on a terminal; nothing when stdout is a file or a pipe.
class Progress {
 public:
  explicit Progress(std::string label) : label_(std::move(label)), enabled_(isatty(STDOUT_FILENO) == 1) {}
  ~Progress() {
    if (enabled_ && drawn_ >= 0) std::cout << "\r\033[2K" << std::flush;
  }
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void update(double t, double duration) {
    if (!enabled_ || !(duration > 0.0)) return;
    const int percent = static_cast<int>(std::clamp(100.0 * t / duration, 0.0, 100.0));
    if (percent == drawn_) return;
    drawn_ = percent;
    constexpr int kWidth = 30;
    const int filled = percent * kWidth / 100;
    std::cout << "\r" << label_ << " [" << std::string(static_cast<std::size_t>(filled), '#')
              << std::string(static_cast<std::size_t>(kWidth - filled), '.') << "] " << std::setw(3) << percent
              << "%  t = " << std::fixed << std::setprecision(1) << t << " / " << duration << " s" << std::flush;
  }

 private:
  std::string label_;
  bool enabled_;
  int drawn_{-1};
};

sim::RunResult run_one(const sim::Scenario& scenario, const sim::PolicyInfo& policy, const SimulateOptions& o,
                       bool record, const std::string& label) {
  sim::RunOptions run;
  run.record_replay = record;
  if (!o.resolution.empty()) std::tie(run.camera_width, run.camera_height) = parse_resolution(o.resolution);
  auto progress = std::make_shared<Progress>(label);
  run.progress = [progress](double t, double duration) { progress->update(t, duration); };
  return sim::run_closed_loop(scenario, policy, run);
}

// Whether a run shows what its scenario expects: with avoidance, no collision and the goal reached when feasible
// (or a stop without reaching it when not); without avoidance, a collision exactly where one is expected.
std::string verdict(const sim::Report& r) {
  if (!r.avoidance) {
    return r.collided == r.expect_baseline_collides ? (r.collided ? "collides (expected)" : "clear (expected)")
                                                    : (r.collided ? "COLLIDES (unexpected)" : "clear (UNEXPECTED)");
  }
  if (r.collided) return "FAIL: collision";
  if (r.expect_feasible) return r.reached_goal ? "pass" : "FAIL: goal not reached";
  return r.stops > 0 && !r.reached_goal ? "pass (stopped and waited)" : "FAIL: no stop-and-wait";
}

bool passed(const sim::Report& r) { return verdict(r).rfind("pass", 0) == 0; }

std::string cell(double x, int digits) {
  if (std::isnan(x)) return "-";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << x;
  return s.str();
}

void print_table(const std::vector<sim::Report>& reports, bool timing) {
  std::vector<std::vector<std::string>> rows = {{"scenario", "collided", "min_clear_m", "goal", "t_goal_s", "replans",
                                                 "stops", "frames", "cycle_med_ms", "cycle_p99_ms", "appear_s",
                                                 "clear_s", "outcome"}};
  for (const auto& r : reports) {
    rows.push_back({r.scenario, r.collided ? "YES" : "no", cell(r.min_clearance, 3), r.reached_goal ? "yes" : "no",
                    cell(r.time_to_goal, 2), std::to_string(r.replans), std::to_string(r.stops),
                    std::to_string(r.frames), timing ? cell(r.cycle_ms.median, 2) : "-",
                    timing ? cell(r.cycle_ms.p99, 2) : "-", cell(r.appear_latency_s, 3), cell(r.clear_latency_s, 3),
                    verdict(r)});
  }
  std::vector<std::size_t> width(rows[0].size(), 0);
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  }
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      std::cout << std::left << std::setw(static_cast<int>(width[c])) << row[c] << (c + 1 < row.size() ? "  " : "\n");
    }
  }
}

// The suite report: its settings and one report_json() object per scenario, one per line.
std::string suite_json(const std::string& suite, const sim::PolicyInfo& policy, const std::vector<std::string>& rows) {
  std::string text = "{\n  \"avoidance\": " + nlohmann::json(policy.avoids).dump() +
                     ",\n  \"policy\": " + nlohmann::json(policy.name).dump() + ",\n  \"scenarios\": [";
  for (std::size_t i = 0; i < rows.size(); ++i) text += (i == 0 ? "\n    " : ",\n    ") + rows[i];
  return text + "\n  ],\n  \"suite\": " + nlohmann::json(suite).dump() + "\n}\n";
}

void run_suite(const SimulateOptions& o, const sim::PolicyInfo& policy, Context& context) {
  if (!o.scenario.empty()) throw UsageError("--suite runs a directory; give no SCENARIO with it");
  if (!o.html.empty()) throw UsageError("--html writes one replay; it cannot be used with --suite");
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(o.suite, ec)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  if (ec) throw InputError(o.suite + ": cannot read directory (" + ec.message() + ")");
  if (files.empty()) throw InputError(o.suite + ": no *.yaml scenario files");
  std::sort(files.begin(), files.end());
  std::vector<sim::Scenario> scenarios;
  for (const auto& f : files) scenarios.push_back(load(f.string(), o.duration));  // all bad input before any run
  std::vector<sim::Report> reports;
  std::vector<std::string> rows;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const std::string label =
        "[" + std::to_string(i + 1) + "/" + std::to_string(scenarios.size()) + "] " + scenarios[i].name;
    sim::RunResult result = run_one(scenarios[i], policy, o, false, label);
    rows.push_back(sim::report_json(result.report, {.timing = !o.no_timing}));
    reports.push_back(std::move(result.report));
  }
  std::cout << "suite " << o.suite << ", policy " << policy.name
            << (policy.avoids ? "" : " (NO AVOIDANCE: baseline that only follows the path)") << "\n";
  print_table(reports, !o.no_timing);
  if (!o.report.empty()) {
    write_file(o.report, suite_json(o.suite, policy, rows));
    std::cout << "report: " << o.report << "\n";
  }
  if (policy.avoids && !std::all_of(reports.begin(), reports.end(), passed)) context.exit_code = kFailure;
}

void run_single(const SimulateOptions& o, const sim::PolicyInfo& policy, Context& context) {
  const sim::Scenario scenario = load(o.scenario, o.duration);
  sim::RunResult result = run_one(scenario, policy, o, !o.html.empty(), scenario.name);
  const sim::ReportJsonOptions json_options{.timing = !o.no_timing};
  std::cout << sim::report_summary(result.report);
  if (!o.report.empty()) {
    write_file(o.report, sim::report_json(result.report, json_options) + "\n");
    std::cout << "report: " << o.report << "\n";
  }
  if (!o.html.empty()) {
    write_file(o.html, render_replay_html(sim::replay_json(scenario, result.report, result.frames, json_options)));
    std::cout << "replay: " << o.html << "\n";
  }
  // Without avoidance a collision is the baseline's expected outcome, not a failure of the run.
  if (policy.avoids && result.report.collided) context.exit_code = kFailure;
}

}  // namespace

void register_simulate(CLI::App& app, Context& context) {
  auto* cmd = app.add_subcommand(
      "simulate",
      "Closed-loop simulation: the arm follows its path while obstacles move, seen only through a simulated depth "
      "camera; reports ground-truth clearance, collisions, goal, decisions, latencies and cycle times");
  auto o = std::make_shared<SimulateOptions>();
  cmd->add_option("scenario", o->scenario, "Scenario file (YAML); default: the built-in crossing-arm demo");
  cmd->add_option("--report", o->report, "Write the report (JSON) to this file");
  cmd->add_option("--html", o->html, "Write a self-contained HTML replay to this file");
  cmd->add_option("--policy", o->policy,
                  "Decision-maker (default: the avoidance controller when built in):" + policy_list());
  cmd->add_option("--suite", o->suite, "Run every *.yaml in this directory; print a table, --report writes all rows");
  cmd->add_option("--resolution", o->resolution,
                  "Render the camera at WIDTHxHEIGHT instead of the scenario's (e.g. 128x106 for quick runs)");
  cmd->add_option("--duration", o->duration, "Simulate this many seconds instead of the scenario's duration")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--no-timing", o->no_timing,
                "Leave wall-clock fields out of the report and replay (then same scenario and seed, same bytes)");
  cmd->callback([o, &context] {
    const sim::PolicyInfo& policy = choose_policy(o->policy);
    if (!o->resolution.empty()) (void)parse_resolution(o->resolution);
    if (!o->suite.empty()) {
      run_suite(*o, policy, context);
    } else {
      run_single(*o, policy, context);
    }
  });
}

}  // namespace veer::cli
