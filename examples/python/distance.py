#!/usr/bin/env python3
"""Distance between two shapes with veer: one query, then a sweep of poses in one call.

    PYTHONPATH=build/release/python python3 examples/python/distance.py
"""
import numpy as np

import veer


def main():
    # A link-like cylinder and a box-shaped obstacle 0.5 m away along x, the box turned 30 degrees about z.
    arm = veer.Cylinder(radius=0.06, length=0.4).at(veer.Pose([0.0, 0.0, 0.5]), margin=0.02)
    turn = [0.0, 0.0, np.sin(np.pi / 12), np.cos(np.pi / 12)]
    box = veer.Box([0.2, 0.3, 0.4]).at(veer.Pose([0.5, 0.1, 0.5], turn))
    r = veer.distance(arm, box)
    print(f"cylinder (padded 0.02 m) to box: {r.status}, distance {r.distance:.4f} m "
          f"after {r.iterations} GJK iterations")
    print(f"  witness on the cylinder {np.round(r.p_a, 4)}, on the box {np.round(r.p_b, 4)}, "
          f"normal {np.round(r.normal, 4)}")

    # The box sliding towards the cylinder and through it: 11 poses, one call, warm-started.
    poses = np.tile(box.pose.matrix, (11, 1, 1))
    poses[:, 0, 3] = np.linspace(0.5, 0.0, 11)
    many = veer.distance_many(arm.shape, box.shape, arm.pose.matrix, poses, margin_a=arm.margin)
    print("box x (m)  distance (m)  status")
    for x, d, s in zip(poses[:, 0, 3], many["distance"], many["status"]):
        print(f"{x:9.2f}  {d:12.4f}  {veer.DISTANCE_STATUS[s]}")


if __name__ == "__main__":
    main()
