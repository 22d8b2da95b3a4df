# The default demo (`veer simulate` without a scenario runs this file, compiled in).
# Baxter's left arm sweeps its hand from the front of the table to the left while a person reaches across the
# table into the arm's path with a forearm, holds there for a few seconds and withdraws.
name: crossing-arm
description: forearm reaches into the sweep and holds, then withdraws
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
  - name: forearm
    capsule: {radius: 0.045, a: [0.842, 0.804, 0.28], b: [0.572, 0.615, 0.28]}
    motion:
      - {t: 0.0, offset: [1.065, 0.746, 0.0]}
      - {t: 0.3, offset: [1.065, 0.746, 0.0]}
      - {t: 1.5, offset: [0.0, 0.0, 0.0]}
      - {t: 6.0, offset: [0.0, 0.0, 0.0]}
      - {t: 7.5, offset: [1.065, 0.746, 0.0]}
safe_distance: 0.10
duration: 12.0
seed: 1
expect: {feasible: true, baseline_collides: true}
