#!/usr/bin/env python3
"""A closed-loop simulation with avoidance; plots the arm's clearance and the cycle time to a PNG.

    PYTHONPATH=build/release/python python3 examples/python/simulate_plot.py [SCENARIO.yaml] [--out plot.png]

Without a scenario it runs the built-in demo (data/scenarios/crossing.yaml): a forearm crossing the path of
Baxter's left arm, seen only through a simulated Kinect V2.
"""
import argparse
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import veer  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", help="scenario file (default: the built-in demo)")
    parser.add_argument("--out", default="simulation.png", help="PNG to write (default simulation.png)")
    parser.add_argument("--duration", type=float, help="simulate this many seconds instead of the scenario's")
    parser.add_argument("--resolution", help="camera WIDTHxHEIGHT instead of the scenario's, e.g. 128x106")
    args = parser.parse_args()
    resolution = tuple(int(v) for v in args.resolution.split("x")) if args.resolution else None
    try:
        report = veer.simulate(args.scenario, policy="avoid", duration=args.duration, resolution=resolution,
                               frames=True)
    except ValueError as e:
        sys.exit(f"simulate_plot.py: {e}")
    timeline = report["timeline"]
    t = timeline["t_s"]
    print(f"{report['scenario']}: {report['frames']} frames, collided {report['collided']}, "
          f"reached goal {report['reached_goal']}, replans {report['replans']}, stops {report['stops']}")
    print(f"minimum true clearance {report['min_clearance']:.3f} m (safe distance {report['safe_distance']} m); "
          f"cycle time median {report['cycle_ms']['median']:.2f} ms, p99 {report['cycle_ms']['p99']:.2f} ms")

    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
    top.plot(t, np.where(np.isfinite(timeline["clearance_true"]), timeline["clearance_true"], np.nan),
             label="true clearance")
    top.plot(t, timeline["clearance_perceived"], ".", markersize=3, label="perceived (padded arm to hulls)")
    top.axhline(report["safe_distance"], color="tab:red", linestyle="--", label="safe distance")
    top.set_ylabel("clearance (m)")
    top.legend(loc="upper right", fontsize="small")
    bottom.plot(t, timeline["cycle_ms"], color="tab:green")
    bottom.set_ylabel("cycle time (ms)")
    bottom.set_xlabel("time (s)")
    fig.suptitle(f"{report['scenario']} with avoidance")
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    print(f"plot: {args.out}")


if __name__ == "__main__":
    main()
