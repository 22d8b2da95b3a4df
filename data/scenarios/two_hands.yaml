# Two separate hands: the first enters the sweep early, the second later further along the path.
name: two-hands
description: "one hand early near the start, another later near the goal"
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
  - name: left_hand
    capsule: {radius: 0.045, a: [0.945, 0.615, 0.2], b: [0.639, 0.491, 0.2]}
    motion:
      - {t: 0, offset: [0.556, 0.225, 0]}
      - {t: 0.1, offset: [0.556, 0.225, 0]}
      - {t: 0.75, offset: [0, 0, 0]}
      - {t: 4, offset: [0, 0, 0]}
      - {t: 5, offset: [1.298, 0.524, 0]}
  - name: right_hand
    capsule: {radius: 0.045, a: [0.51, 1.098, 0.15], b: [0.355, 0.806, 0.15]}
    motion:
      - {t: 0, offset: [0.329, 0.618, 0]}
      - {t: 0.5, offset: [0.329, 0.618, 0]}
      - {t: 1.7, offset: [0, 0, 0]}
      - {t: 7, offset: [0, 0, 0]}
      - {t: 8, offset: [0.657, 1.236, 0]}
safe_distance: 0.10
duration: 12
seed: 1
expect: {feasible: true, baseline_collides: true}
