# A forearm sweeps across the arm's path at 1.5 m/s, against the arm's motion, and is gone.
name: fast-crossing
description: "a forearm crosses the sweep at 1.5 m/s against it"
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
    capsule: {radius: 0.045, a: [0.736, 0.931, 0.2], b: [0.488, 0.683, 0.2]}
    motion:
      - {t: 0, offset: [-1.0605, 1.0605, 0]}
      - {t: 0.35, offset: [-1.0605, 1.0605, 0]}
      - {t: 2.35, offset: [1.0605, -1.0605, -0]}
safe_distance: 0.10
duration: 10
seed: 1
expect: {feasible: true, baseline_collides: true}
