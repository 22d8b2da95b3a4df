# A box (a tote) is put on the table in the arm's path mid-motion and stays: go around it. It is lowered from half
# a metre above at 1 m/s, as a person puts a tote down (it used to appear out of nothing, falling 2 m in 50 ms,
# 4 cm from the moving wrist: no arm with a 4 rad/s^2 limit stops in that distance, and no person moves so).
name: static-intrusion
description: "a tote is lowered onto the table in the path at 1 m/s, lands at 0.95 s and stays"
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
  - name: tote
    box: {size: [0.3, 0.3, 0.26], position: [0.63, 0.825, -0.05]}
    motion:
      - {t: 0, offset: [0, 0, 0.5]}
      - {t: 0.45, offset: [0, 0, 0.5]}
      - {t: 0.95, offset: [0, 0, 0]}
safe_distance: 0.10
duration: 12
seed: 1
expect: {feasible: true, baseline_collides: true}
