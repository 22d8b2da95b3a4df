// Python bindings of the avoidance and sim layers: joint paths, the controller's settings, step() and its decision,
// scenarios and the closed-loop simulation with its report (the library's JSON of it, as a dict) and HTML replay.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "veer/avoidance/controller.hpp"
#include "veer/error.hpp"
#include "veer/io/controller_config_file.hpp"
#include "veer/io/scenario_file.hpp"
#include "veer/sim/closed_loop.hpp"
#include "veer/sim/default_scenario.hpp"
#include "veer/sim/policy.hpp"
#include "veer/sim/prepare_scenario.hpp"
#include "veer/sim/replay.hpp"
#include "veer/sim/report.hpp"
#ifdef VEER_PYTHON_HTML
#include "replay_html.hpp"
#endif

namespace veer::python {

namespace {

using avoidance::ControllerConfig;
using avoidance::Decision;
using planning::JointPath;

py::object json_loads(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

std::vector<Eigen::VectorXd> waypoints_of(const py::handle& object) {
  const DoubleArray a = as_double_array(object, "JointPath: waypoints");
  if (a.ndim() != 2) throw InputError("JointPath: waypoints: need a (K, dof) array");
  std::vector<Eigen::VectorXd> waypoints(static_cast<std::size_t>(a.shape(0)));
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    waypoints[i] = Eigen::Map<const Eigen::VectorXd>(a.data() + i * a.shape(1), a.shape(1));
  }
  return waypoints;  // JointPath checks them (count, dimension, finite)
}

py::array_t<double> array_of_vector(const Eigen::VectorXd& v) {
  py::array_t<double> out(v.size());
  std::copy(v.data(), v.data() + v.size(), out.mutable_data());
  return out;
}

py::array_t<double> waypoint_array(const JointPath& path) {
  py::array_t<double> out({py::ssize_t{path.waypoint_count()}, py::ssize_t{path.dimension()}});
  for (int i = 0; i < path.waypoint_count(); ++i) {
    std::copy(path.waypoint(i).data(), path.waypoint(i).data() + path.dimension(),
              out.mutable_data() + i * path.dimension());
  }
  return out;
}

// The controller and the clock it was made with.
struct ControllerHandle {
  avoidance::Controller controller;
};

// A scenario from a file path, a dict (written as JSON, which is YAML) or None (the built-in default demo).
sim::Scenario scenario_of(const py::handle& scenario) {
  if (scenario.is_none()) {
    return io::parse_scenario(sim::default_scenario_yaml(), std::string(sim::default_scenario_source()), ".");
  }
  if (py::isinstance<py::dict>(scenario)) {
    const std::string text = py::module_::import("json").attr("dumps")(scenario).cast<std::string>();
    return io::parse_scenario(text, "scenario (dict)", std::filesystem::current_path());
  }
  return io::read_scenario_file(scenario.cast<std::filesystem::path>());
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw InputError(path.string() + ": cannot write file");
}

py::dict frames_of(const std::vector<sim::ReplayFrame>& frames) {
  const auto n = static_cast<py::ssize_t>(frames.size());
  py::array_t<double> t(n), clearance(n), perceived(n), cycle(n);
  py::array_t<std::int32_t> hulls(n);
  py::list decisions;
  for (py::ssize_t i = 0; i < n; ++i) {
    const sim::ReplayFrame& f = frames[i];
    t.mutable_data()[i] = f.t_s;
    clearance.mutable_data()[i] = f.clearance_true;
    perceived.mutable_data()[i] = f.closest ? f.closest->distance : std::numeric_limits<double>::quiet_NaN();
    cycle.mutable_data()[i] = f.cycle_ms;
    hulls.mutable_data()[i] = static_cast<std::int32_t>(f.hulls.size());
    decisions.append(sim::action_name(f.decision));
  }
  py::dict d;
  d["t_s"] = t;
  d["clearance_true"] = clearance;
  d["clearance_perceived"] = perceived;
  d["cycle_ms"] = cycle;
  d["hulls"] = hulls;
  d["decision"] = decisions;
  return d;
}

}  // namespace

void bind_avoidance(py::module_& m) {
  py::class_<JointPath>(m, "JointPath", "A piecewise-linear path in joint space (rad), arc length s in joint space.")
      .def(py::init([](const py::handle& waypoints) { return JointPath(waypoints_of(waypoints)); }),
           py::arg("waypoints"),
           "From a (K, dof) float64 array of waypoints; raises ValueError naming a non-finite waypoint.")
      .def_property_readonly("dimension", &JointPath::dimension, "Joints.")
      .def_property_readonly("length", &JointPath::length, "Arc length, rad.")
      .def_property_readonly("waypoints", &waypoint_array, "(K, dof) waypoints (a copy).")
      .def(
          "at", [](const JointPath& p, double s) { return array_of_vector(p.at(s)); }, py::arg("s"),
          "Configuration at arc length s (clamped to [0, length]).")
      .def(
          "closest_s",
          [](const JointPath& p, const py::handle& q) {
            const std::vector<double> v = vector_of(q, "q");
            return p.arc_length(
                p.closest_position(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()))));
          },
          py::arg("q"), "Arc length of the point of the path nearest to q.");

  py::class_<ControllerConfig>(m, "ControllerConfig",
                               "Settings of the avoidance controller (docs/avoidance.md); defaults as in C++.")
      .def(py::init<>())
      .def_static(
          "from_yaml",
          [](const std::string& text) { return io::parse_controller_config(text, "ControllerConfig.from_yaml"); },
          py::arg("text"), "Reads a `controller:` block's YAML text (the fields of docs/avoidance.md).")
      .def_readwrite("safe_distance_m", &ControllerConfig::safe_distance_m,
                     "Clearance the method keeps (m, > 0); below it the arm slows down.")
      .def_readwrite("stop_distance_m", &ControllerConfig::stop_distance_m,
                     "Protective stop below this clearance (m, >= 0, < safe distance).")
      .def_readwrite("check_distance_m", &ControllerConfig::check_distance_m,
                     "The path ahead is checked within this clearance (m, >= safe distance).")
      .def_readwrite("prediction_horizon_s", &ControllerConfig::prediction_horizon_s,
                     "Look-ahead of the obstacle motion (s, >= 0; 0 = off).")
      .def_readwrite("min_tracked_speed_mps", &ControllerConfig::min_tracked_speed_mps,
                     "Obstacles slower than this count as still (m/s).")
      .def_readwrite("obstacle_margin_m", &ControllerConfig::obstacle_margin_m,
                     "Growth of every perceived obstacle (m, >= 0).")
      .def_readwrite("static_clearance_m", &ControllerConfig::static_clearance_m,
                     "Clearance a re-planned path keeps from the static scene (m).")
      .def_readwrite("local_goal_margin_m", &ControllerConfig::local_goal_margin_m,
                     "Extra clearance of the local goal over the safe distance (m).")
      .def_readwrite("local_goal_resolution", &ControllerConfig::local_goal_resolution,
                     "Resolution of the local-goal search along the path (rad, > 0).")
      .def_readwrite("resume_distance_m", &ControllerConfig::resume_distance_m,
                     "Clearance to resume after a protective stop (m, >= stop distance).")
      .def_readwrite("min_speed_factor", &ControllerConfig::min_speed_factor,
                     "Slowest speed factor near an obstacle on a free path, (0, 1].")
      .def_readwrite("planner", &ControllerConfig::planner, "OMPL planner of the local re-plan, e.g. RRTConnect.")
      .def_readwrite("plan_region_rad", &ControllerConfig::plan_region_rad,
                     "The re-plan samples within this much of the start-goal box (rad, > 0).")
      .def_readwrite("plan_budget_s", &ControllerConfig::plan_budget_s,
                     "Wall-clock budget of one local re-plan (s, > 0).")
      .def_readwrite("plan_max_iterations", &ControllerConfig::plan_max_iterations,
                     "Cap on planner iterations (0 = none).")
      .def_readwrite("shortcut_attempts", &ControllerConfig::shortcut_attempts,
                     "Random shortcut attempts on a local path.")
      .def_readwrite("seed", &ControllerConfig::seed, "Seed of the re-planner: same inputs and seed, same decisions.")
      .def_readwrite("evade", &ControllerConfig::evade,
                     "Step aside instead of holding a stop where an obstacle is coming.")
      .def_readwrite("evade_speed_scale", &ControllerConfig::evade_speed_scale,
                     "Speed of a step aside, fraction of the velocity limits, (0, 1].")
      .def_readwrite("use_octree", &ControllerConfig::use_octree,
                     "Confirm hull contacts against the octree's voxels (FCL).")
      .def_readwrite("stale_timeout_s", &ControllerConfig::stale_timeout_s,
                     "No usable frame for longer than this stops the arm (s, > 0).")
      .def_readwrite("deadline_s", &ControllerConfig::deadline_s,
                     "A step computing longer than this stops the arm (s, >= 0; 0 = off).")
      .def_readwrite("max_path_checks", &ControllerConfig::max_path_checks,
                     "Samples a path check may spend before it counts as a collision (> 0).")
      .def_readwrite("real_time", &ControllerConfig::real_time,
                     "Wall-clock re-plan budget and deadline on (real use); off: work budgets only (reproducible).")
      .def_readwrite("ssm", &ControllerConfig::ssm, "Speed and separation monitoring (ISO/TS 15066) on.")
      .def_readwrite("camera_latency_s", &ControllerConfig::camera_latency_s,
                     "Age of a frame when it reaches the controller (s, >= 0).")
      .def_readwrite("command_latency_s", &ControllerConfig::command_latency_s,
                     "Time from a decision to its first effect on the arm (s, >= 0).")
      .def_readwrite("control_period_s", &ControllerConfig::control_period_s, "Period of the steps (s, > 0).")
      .def_readwrite("braking_deceleration", &ControllerConfig::braking_deceleration,
                     "Deceleration every joint can brake with (rad/s^2, > 0).")
      .def_readwrite("braking_jerk", &ControllerConfig::braking_jerk, "Jerk limit of that braking (rad/s^3, > 0).")
      .def_readwrite("unknown_obstacle_speed_mps", &ControllerConfig::unknown_obstacle_speed_mps,
                     "Speed of an obstacle whose speed is not known yet (m/s, >= 0).")
      .def_readwrite("intrusion_distance_m", &ControllerConfig::intrusion_distance_m,
                     "C of ISO/TS 15066: reach of a body part past its perceived hull (m, >= 0).")
      .def(
          "validate", [](const ControllerConfig& c) { c.validate("ControllerConfig"); },
          "Raises ValueError naming the field when a value is out of range.");

  py::class_<Decision>(m, "Decision", "One controller step's answer, with what it was based on.")
      .def_property_readonly(
          "action", [](const Decision& d) { return avoidance::to_string(d.action); },
          "\"follow\", \"replan\", \"slow\" or \"stop\".")
      .def_property_readonly(
          "reason", [](const Decision& d) { return avoidance::to_string(d.reason); }, "Why, e.g. \"too_close\".")
      .def_property_readonly(
          "path", [](const Decision& d) -> py::object { return d.path ? py::cast(*d.path) : py::none(); },
          "The new path (JointPath) for action \"replan\", else None.")
      .def_readonly("speed_factor", &Decision::speed_factor, "Fraction of full speed.")
      .def_readonly("path_speed_scale", &Decision::path_speed_scale, "New path: fraction of the velocity limits.")
      .def_property_readonly(
          "closest",
          [](const Decision& d) -> py::object {
            if (!d.closest) return py::none();
            py::dict c;
            c["distance"] = d.closest->distance;
            c["shape"] = d.closest->shape;
            c["link"] = d.closest->link;
            c["obstacle"] = d.closest->obstacle;
            c["p_arm"] = array_of(d.closest->p_arm_W);
            c["p_obstacle"] = array_of(d.closest->p_obstacle_W);
            return c;
          },
          "The closest (link shape, obstacle) pair measured (dict), or None.")
      .def_property_readonly(
          "predicted",
          [](const Decision& d) -> py::object {
            if (!d.predicted) return py::none();
            py::dict p;
            p["s"] = d.predicted->s;
            p["distance_ahead"] = d.predicted->distance_ahead;
            p["link"] = d.predicted->link;
            p["obstacle"] = d.predicted->obstacle;
            return p;
          },
          "The first collision predicted on the path ahead (dict), or None.")
      .def_readonly("path_checked", &Decision::path_checked, "A path check ran this step.")
      .def_readonly("replan_attempted", &Decision::replan_attempted, "A local re-plan ran this step.")
      .def_property_readonly(
          "times",
          [](const Decision& d) {
            py::dict t;
            t["monitor_s"] = d.times.monitor_s;
            t["path_check_s"] = d.times.path_check_s;
            t["local_goal_s"] = d.times.local_goal_s;
            t["replan_s"] = d.times.replan_s;
            t["total_s"] = d.times.total_s;
            return t;
          },
          "Compute time per stage, seconds.")
      .def_readonly("faults_caught", &Decision::faults_caught, "Steps answered by the last-resort catch so far.")
      .def("__repr__", [](const Decision& d) {
        return std::string("<veer.Decision ") + avoidance::to_string(d.action) + " (" + avoidance::to_string(d.reason) +
               ")>";
      });

  py::class_<ControllerHandle>(m, "Controller",
                               "The per-frame avoidance controller: distance monitor, path check, local goal and "
                               "local re-plan; deterministic given its inputs (and a deadline of 0).")
      .def(py::init([](const robot::RobotModel& model, const std::vector<geometry::PlacedShape>& static_scene,
                       const ControllerConfig& config) {
             return std::make_unique<ControllerHandle>(
                 ControllerHandle{avoidance::Controller(model, static_scene, config)});
           }),
           py::arg("robot"), py::arg("static_scene") = std::vector<geometry::PlacedShape>{},
           py::arg("config") = ControllerConfig{},
           "`robot`: a RobotModel whose padding is the safety margin; `static_scene`: PlacedShapes the global path "
           "was planned against. Raises ValueError for invalid settings or shapes.")
      .def(
          "step",
          [](ControllerHandle& c, double t, const py::handle& q, const py::handle& qdot, const JointPath& path,
             const perception::ObstacleSet* obstacles, bool new_frame, double path_s) {
            const std::vector<double> q_values = vector_of(q, "step: q");
            const std::vector<double> qdot_values = vector_of(qdot, "step: qdot");
            avoidance::ControllerInput input;
            input.t_s = t;
            input.q = q_values;
            input.qdot = qdot_values;
            input.path = &path;
            input.path_s = path_s;
            input.obstacles = obstacles;
            input.new_frame = new_frame;
            py::gil_scoped_release release;
            return c.controller.step(input);
          },
          py::arg("t"), py::arg("q"), py::arg("qdot"), py::arg("path"), py::arg("obstacles") = nullptr,
          py::arg("new_frame") = false, py::arg("path_s") = std::numeric_limits<double>::quiet_NaN(),
          "The decision for one step at time t (s): joint state q, qdot, the path being executed, the newest "
          "ObstacleSet (None before the first frame) and whether it is a frame no earlier step saw. path_s: the "
          "arm's arc length on `path` (NaN: the nearest point). Never raises for a bad state: that is a stop with "
          "reason \"invalid_state\" (wrong-dtype arrays raise ValueError). Releases the GIL.")
      .def_property_readonly(
          "config", [](const ControllerHandle& c) { return c.controller.config(); }, "The settings (a copy).")
      .def_property_readonly(
          "robot", [](const ControllerHandle& c) { return c.controller.robot(); }, "The robot (a copy).");

  m.def(
      "default_scenario_yaml", [] { return std::string(sim::default_scenario_yaml()); },
      "The built-in demo scenario's YAML text (data/scenarios/crossing.yaml).");
  m.def(
      "policies",
      [] {
        py::list out;
        for (const auto& p : sim::policies()) out.append(py::make_tuple(p.name, p.summary, p.avoids));
        return out;
      },
      "The built-in policies: (name, summary, avoids) tuples.");

  m.def(
      "simulate",
      [](const py::handle& scenario_arg, const std::string& policy_name, const py::object& duration,
         const py::object& resolution, const py::object& html, bool timing, bool frames) {
        sim::Scenario scenario = scenario_of(scenario_arg);
        if (!duration.is_none()) {
          if (!py::isinstance<py::float_>(duration) && !py::isinstance<py::int_>(duration)) {
            throw InputError("simulate: duration: need a number of seconds");
          }
          const double d = duration.cast<double>();
          if (!std::isfinite(d) || !(d > 0.0))
            throw InputError("simulate: duration: " + std::to_string(d) + ", need > 0");
          scenario.duration_s = d;
        }
        const sim::PolicyInfo* policy = sim::find_policy(policy_name);
        if (policy == nullptr) {
          std::string known;
          for (const auto& p : sim::policies()) known += std::string(known.empty() ? "" : ", ") + p.name;
          throw InputError("simulate: policy: unknown policy '" + policy_name + "' (known: " + known + ")");
        }
        sim::RunOptions run;
        run.record_replay = !html.is_none() || frames;
        if (!resolution.is_none()) {
          std::pair<int, int> wh;
          try {
            wh = resolution.cast<std::pair<int, int>>();
          } catch (const py::cast_error&) {
            throw InputError("simulate: resolution: need (width, height)");
          }
          if (wh.first < 16 || wh.second < 16 || wh.first > 4096 || wh.second > 4096) {
            throw InputError("simulate: resolution: need (width, height) with 16..4096 pixels each");
          }
          std::tie(run.camera_width, run.camera_height) = wh;
        }
#ifndef VEER_PYTHON_HTML
        if (!html.is_none()) throw InputError("simulate: html: this veer was built without the replay writer");
#endif
        sim::RunResult result = [&] {
          py::gil_scoped_release release;
          const sim::Scenario prepared = sim::prepare_scenario(std::move(scenario));
          sim::RunResult r = sim::run_closed_loop(prepared, *policy, run);
#ifdef VEER_PYTHON_HTML
          if (!html.is_none()) {
            py::gil_scoped_acquire acquire;
            const auto path = html.cast<std::filesystem::path>();
            std::string page;
            {
              py::gil_scoped_release again;
              page = cli::render_replay_html(sim::replay_json(prepared, r.report, r.frames, {.timing = timing}));
            }
            write_text(path, page);
          }
#endif
          return r;
        }();
        py::dict report = json_loads(sim::report_json(result.report, {.timing = timing}));
        if (frames) report["timeline"] = frames_of(result.frames);
        return report;
      },
      py::arg("scenario") = py::none(), py::arg("policy") = "avoid", py::arg("duration") = py::none(),
      py::arg("resolution") = py::none(), py::arg("html") = py::none(), py::arg("timing") = true,
      py::arg("frames") = false,
      "Runs a scenario (a file path, a dict of the scenario format, or None for the built-in demo) in closed "
      "loop, as `veer simulate` does, and returns the report as a dict (the fields of the report JSON). "
      "policy: \"avoid\" or \"none\"; duration: seconds instead of the scenario's; resolution: (width, height) "
      "of the simulated camera; html: write the self-contained HTML replay there; timing=False leaves out the "
      "wall-clock fields; frames=True adds report[\"timeline\"], per processed camera frame: t_s, "
      "clearance_true, clearance_perceived, cycle_ms, hulls (arrays) and decision (list). Releases the GIL.");
}

}  // namespace veer::python
