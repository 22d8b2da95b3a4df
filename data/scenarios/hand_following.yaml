# A hand follows the arm's gripper along the sweep 0.4 rad (about 30 cm) behind it at the gripper's height, as someone
# guiding a part would, and withdraws once the arm has arrived: the arm moves away from it; stopping lets it catch up.
name: hand-following
description: "a hand trails the gripper 30 cm behind along the sweep, then withdraws"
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
    capsule: {radius: 0.045, a: [0.824, 0.235, 0.03], b: [1.024, 0.248, 0.03]}
    motion:
      - {t: 0, offset: [0.3, 0.02, 0]}
      - {t: 0.2, offset: [0.3, 0.02, 0]}
      - {t: 0.8, offset: [0, 0, 0]}
      - {t: 1.2, offset: [-0.008, 0.136, 0]}
      - {t: 1.6, offset: [-0.04, 0.269, 0]}
      - {t: 2.0, offset: [-0.096, 0.394, 0]}
      - {t: 2.4, offset: [-0.172, 0.507, 0]}
      - {t: 2.8, offset: [-0.268, 0.604, 0]}
      - {t: 3.2, offset: [-0.308, 0.636, 0]}
      - {t: 4.5, offset: [-0.308, 0.636, 0]}
      - {t: 5.5, offset: [-0.148, 0.853, 0]}
safe_distance: 0.10
duration: 10
seed: 1
expect: {feasible: true, baseline_collides: false}
