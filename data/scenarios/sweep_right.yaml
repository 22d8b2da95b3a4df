# The reverse sweep: the hand moves from the left back to the front while a forearm reaches in from the left side.
name: sweep-right
description: "the arm sweeps back to the front while a forearm comes in from the side"
robot: baxter_left
start: [0.55, -0.2, 0.0, 0.6, 0.0, 1.1, 0.0]
goal:  [-0.75, -0.2, 0.0, 0.6, 0.0, 1.1, 0.0]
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
    capsule: {radius: 0.045, a: [0.887, 0.734, 0.22], b: [0.584, 0.559, 0.22]}
    motion:
      - {t: 0, offset: [0, 1.2, 0]}
      - {t: 0.4, offset: [0, 1.2, 0]}
      - {t: 1.7, offset: [0, 0, 0]}
      - {t: 6, offset: [0, 0, 0]}
      - {t: 7.5, offset: [0, 1.2, 0]}
safe_distance: 0.10
duration: 12
seed: 1
expect: {feasible: true, baseline_collides: true}
