# An arm rests where the path ends and never leaves: the goal is unreachable, the right outcome is to stop and wait.
name: goal-blocked
description: "an object sits on the goal for good: stop and wait"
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
    capsule: {radius: 0.05, a: [0.323, 1.225, 0.05], b: [0.245, 0.935, 0.05]}
    motion:
      - {t: 0, offset: [0.181, 0.676, 0]}
      - {t: 0.3, offset: [0.181, 0.676, 0]}
      - {t: 1.2, offset: [0, 0, 0]}
safe_distance: 0.10
duration: 10
seed: 1
expect: {feasible: false, baseline_collides: true}
