# A screen standing on the table hides part of the forearm from the camera while it reaches into the path.
name: partial-occlusion
description: "a screen on the table hides part of the reaching forearm"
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
  - name: post
    box: {size: [0.12, 0.12, 1.26], position: [1.05, 0.04, 0.45]}
obstacles:
  - name: forearm
    capsule: {radius: 0.045, a: [0.895, 0.778, 0.1], b: [0.607, 0.598, 0.1]}
    motion:
      - {t: 0, offset: [1.102, 0.689, 0]}
      - {t: 0.3, offset: [1.102, 0.689, 0]}
      - {t: 1.5, offset: [0, 0, 0]}
      - {t: 6, offset: [0, 0, 0]}
      - {t: 7.5, offset: [1.102, 0.689, 0]}
safe_distance: 0.10
duration: 12
seed: 1
expect: {feasible: true, baseline_collides: true}
