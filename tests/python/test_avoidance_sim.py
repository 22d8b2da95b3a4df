"""Controller.step against the distances the geometry bindings measure, and simulate() against `veer simulate` on
the same scenario (the report JSON, field for field)."""
import json

import numpy as np
import pytest

import veer

Q = np.array([0.0, -0.3, 0.0, 0.6, 0.0, 0.9, 0.0])


def block_cloud(centre, edge=0.12, step=0.01):
    """Points filling a cube of `edge` metres at `centre` (an obstacle the pipeline turns into one hull)."""
    axis = np.arange(-edge / 2, edge / 2 + 1e-9, step)
    grid = np.stack(np.meshgrid(axis, axis, axis, indexing="ij"), axis=-1).reshape(-1, 3)
    return grid + np.asarray(centre)


def arm_scene(offset):
    """The arm at Q, a path from Q, and a frame of one block `offset` metres from the elbow along +y."""
    robot = veer.baxter("left", padding=0.02)
    elbow = robot.fk(Q)[robot.link_names.index("left_lower_elbow"), :3, 3]
    config = veer.ControllerConfig()
    config.ssm = False  # the stages alone: speed and separation monitoring and latency have tests of their own
    config.camera_latency_s = 0.0
    config.command_latency_s = 0.0
    config.deadline_s = 0.0  # decisions depend on the inputs only (and the re-plan on its iteration cap)
    config.plan_budget_s = 5.0
    config.plan_max_iterations = 5000
    controller = veer.Controller(robot, [], config)
    path = veer.JointPath(np.array([Q, Q + 0.4]))
    pipeline = veer.ObstaclePipeline()
    frame = pipeline.process_cloud(block_cloud(elbow + [0.0, offset, 0.0]), veer.Pose(),
                                   robot=robot.link_shapes(Q), timestamp=0.0)
    return robot, controller, path, frame


def measured_clearance(robot, frame, config):
    """Smallest distance between the padded link shapes and the hulls grown by the controller's margin."""
    grow = config.obstacle_margin_m + frame.hull_margin_m
    return min(veer.distance(link, o.hull.at(veer.Pose(), grow)).distance
               for link in robot.link_shapes(Q, padded=True) for o in frame.obstacles)


def test_no_frame_yet_is_a_stop():
    robot, controller, path, _ = arm_scene(0.5)
    d = controller.step(0.0, Q, np.zeros(7), path)
    assert (d.action, d.reason, d.speed_factor) == ("stop", "no_obstacle_data", 0.0)


@pytest.mark.parametrize("offset, action, reason", [(0.2, "stop", "too_close"), (0.4, "replan", "replanned"),
                                                    (1.2, "follow", "clear")])
def test_decision_follows_the_measured_clearance(offset, action, reason):
    robot, controller, path, frame = arm_scene(offset)
    assert frame.status == "ok" and len(frame) == 1
    d = controller.step(0.0, Q, np.zeros(7), path, frame, new_frame=True)
    assert (d.action, d.reason) == (action, reason)
    expected = measured_clearance(robot, frame, controller.config)
    config = controller.config
    if reason == "clear":
        assert expected > config.check_distance_m and d.speed_factor == 1.0
        return
    assert d.closest["distance"] == pytest.approx(expected, abs=1e-9)
    assert robot.shapes[d.closest["shape"]].link == d.closest["link"]
    if reason == "too_close":
        assert expected < config.stop_distance_m and d.path is None
    else:
        assert config.stop_distance_m < expected < config.check_distance_m
        assert d.path_checked and d.replan_attempted and d.predicted is not None
        np.testing.assert_allclose(d.path.waypoints[0], Q, atol=1e-6)  # a new path starts at the arm


def test_bad_state_is_a_stop_and_bad_arrays_are_refused():
    robot, controller, path, frame = arm_scene(1.2)
    d = controller.step(0.0, Q[:6], np.zeros(6), path, frame, new_frame=True)
    assert (d.action, d.reason) == ("stop", "invalid_state")
    with pytest.raises(ValueError, match="step: q: dtype float32"):
        controller.step(0.0, Q.astype(np.float32), np.zeros(7), path, frame)
    with pytest.raises(ValueError, match="step: qdot: element 2 is not finite"):
        controller.step(0.0, Q, np.array([0, 0, np.nan, 0, 0, 0, 0.0]), path, frame)
    with pytest.raises(ValueError, match="waypoint"):
        veer.JointPath(np.array([Q, Q * np.nan]))
    config = veer.ControllerConfig()
    config.stop_distance_m = 0.5
    with pytest.raises(ValueError, match="stop_distance"):
        veer.Controller(robot, [], config)
    assert veer.ControllerConfig.from_yaml("safe_distance: 0.2").safe_distance_m == 0.2
    with pytest.raises(ValueError, match="bogus"):
        veer.ControllerConfig.from_yaml("bogus: 1")


RUN = {"duration": 2.0, "resolution": (128, 106)}


# Reproducible runs: no re-plan or step depends on the wall clock (the scenarios' default delay is none).
DETERMINISTIC = "\ncontroller:\n  deadline: 0\n  plan_budget: 5\n  plan_max_iterations: 3000\n"


@pytest.mark.parametrize("scenario, policy", [("crossing.yaml", "avoid"), ("crossing.yaml", "none"),
                                              ("head_on.yaml", "avoid")])
def test_simulate_matches_the_cli_report(scenario, policy, repo, tmp_path, cli):
    text = (repo / "data" / "scenarios" / scenario).read_text()
    assert "controller:" not in text
    path = tmp_path / scenario
    path.write_text(text + DETERMINISTIC)
    out = tmp_path / "report.json"
    cli("simulate", path, "--policy", policy, "--duration", RUN["duration"], "--resolution", "128x106",
        "--no-timing", "--report", out, as_json=False)
    expected = veer.load_report(out)
    report = veer.simulate(path, policy=policy, timing=False, **RUN)
    assert report == expected
    assert report["policy"] == policy and report["duration_s"] == RUN["duration"]


def test_simulate_frames_html_and_the_built_in_demo(tmp_path):
    html = tmp_path / "replay.html"
    report = veer.simulate(None, frames=True, html=html, **RUN)
    assert report["scenario"] == "crossing-arm"
    frames = report["timeline"]
    n = frames["t_s"].shape[0]
    assert n == report["frames"] > 0  # one entry per processed camera frame
    assert np.all(np.diff(frames["t_s"]) > 0) and len(frames["decision"]) == n
    # Frames sample the control steps: their smallest true clearance is no smaller than the run's.
    assert np.nanmin(frames["clearance_true"]) >= report["min_clearance"] - 1e-12
    assert np.all(frames["cycle_ms"] > 0) and "cycle_ms" in report
    text = html.read_text()
    assert text.lstrip().lower().startswith("<!doctype html") and "veer-replay" in text


def test_simulate_from_a_dict_and_bad_scenarios(repo, tmp_path):
    with pytest.raises(ValueError, match="unknown policy 'magic'"):
        veer.simulate(None, policy="magic")
    with pytest.raises(ValueError, match="resolution: need"):
        veer.simulate(None, resolution="128x106")
    with pytest.raises(ValueError, match="duration"):
        veer.simulate(None, duration=-1.0)
    with pytest.raises(ValueError, match="scenario \\(dict\\)"):
        veer.simulate({"name": "empty"})
    with pytest.raises(ValueError, match="missing.yaml"):
        veer.simulate(tmp_path / "missing.yaml")
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"hello": 1}))
    with pytest.raises(ValueError, match="not a veer report"):
        veer.load_report(bad)
    (tmp_path / "torn.json").write_text('{"scenario": ')
    with pytest.raises(ValueError, match="torn.json: not JSON"):
        veer.load_report(tmp_path / "torn.json")
