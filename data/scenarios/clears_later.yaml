# A tote is slid across the table into the arm's path (0.5 m/s, arriving at 1.4 s), left there for a few seconds and
# slid out again by 6.2 s: the path is blocked, then clear.
name: clears-later
description: "a tote is slid into the path at 1.4 s and out again at 5.0-6.2 s"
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
    box: {size: [0.3, 0.3, 0.26], position: [0.506, 0.926, -0.05]}
    motion:
      - {t: 0, offset: [0.332, 0.5, 0]}
      - {t: 0.2, offset: [0.332, 0.5, 0]}
      - {t: 1.4, offset: [0, 0, 0]}
      - {t: 5.0, offset: [0, 0, 0]}
      - {t: 6.2, offset: [0.332, 0.5, 0]}
safe_distance: 0.10
duration: 14
seed: 1
expect: {feasible: true, baseline_collides: true}
