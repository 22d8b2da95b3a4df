# A person reaches in from the far side of the table at half a metre per second and rests a hand on the arm's path,
# at the gripper's height, for good: the goal stays reachable over or around it.
name: resting-hand
description: "a hand is carried onto the path at 1.3 s and rests there for good"
robot: baxter_left
start: [-0.75, -0.2, 0.0, 0.6, 0.0, 1.1, 0.0]
goal:  [0.55, -0.2, 0.0, 0.6, 0.0, 1.1, 0.0]
speed_scale: 0.3
camera: {position: [1.2, -0.6, 1.3], look_at: [0.5, 0.5, 0.1], rate: 30, noise: true}
workspace: {min: [-0.3, -0.6, -0.3], max: [1.4, 1.5, 1.1]}
static:
  - name: table
    box: {size: [1.0, 1.7, 0.05], position: [0.75, 0.35, -0.205]}
  - name: torso
    box: {size: [0.3, 0.28, 0.9], position: [-0.1, 0.0, 0.25]}
obstacles:
  - name: hand
    capsule: {radius: 0.045, a: [0.507, 0.801, 0.03], b: [0.647, 0.971, 0.03]}
    motion:
      - {t: 0, offset: [0.253, 0.31, 0]}
      - {t: 0.5, offset: [0.253, 0.31, 0]}
      - {t: 1.3, offset: [0, 0, 0]}
safe_distance: 0.10
duration: 15
seed: 1
expect: {feasible: true, baseline_collides: true}
