"""veer: real-time obstacle avoidance for robot manipulators.

The Python face of the C++ library: convex shapes and their GJK/EPA distance (distance, distance_many),
the obstacle pipeline from depth frames or point clouds to convex hulls (ObstaclePipeline), the PCD / PLY /
depth PNG readers, Baxter and URDF arms with forward kinematics (RobotModel.fk), the avoidance controller
(Controller.step) and the closed-loop simulation (simulate). Every call runs veer's own C++ code; bad input
raises ValueError with veer's message.
"""
import json as _json
import os as _os

from ._veer import *  # noqa: F401,F403 (the extension's classes and functions are the package's API)
from ._veer import __version__  # noqa: F401


def load_report(path):
    """Reads a report written by `veer simulate --report` (or by simulate() saved with json) as a dict.

    Raises ValueError naming the file when it cannot be read, is not JSON or is not a veer report (one run's
    report or a suite's, with its "scenarios").
    """
    name = _os.fspath(path)
    try:
        with open(name, encoding="utf-8") as f:
            report = _json.load(f)
    except OSError as e:
        raise ValueError(f"{name}: cannot read file ({e.strerror})") from None
    except ValueError as e:
        raise ValueError(f"{name}: not JSON ({e})") from None
    is_run = isinstance(report, dict) and {"scenario", "policy", "min_clearance", "collided"} <= report.keys()
    is_suite = isinstance(report, dict) and isinstance(report.get("scenarios"), list) and "suite" in report
    if not (is_run or is_suite):
        raise ValueError(f"{name}: not a veer report (no scenario, policy, min_clearance and collided fields)")
    return report
