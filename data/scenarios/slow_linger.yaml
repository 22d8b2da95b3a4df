# A hand comes into the path and lingers there, drifting slowly, for about nine seconds.
name: slow-linger
description: "a hand drifts slowly in the path for seconds"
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
    capsule: {radius: 0.05, a: [0.58, 0.996, 0.15], b: [0.443, 0.8, 0.15]}
    motion:
      - {t: 0, offset: [0.402, 0.573, 0]}
      - {t: 0.2, offset: [0.402, 0.573, 0]}
      - {t: 1.4, offset: [0, 0, 0]}
      - {t: 4, offset: [0.03, -0.02, 0.03]}
      - {t: 7, offset: [-0.03, 0.03, 0]}
      - {t: 10, offset: [0, 0, 0]}
      - {t: 13, offset: [0.803, 1.147, 0]}
safe_distance: 0.10
duration: 18
seed: 1
expect: {feasible: true, baseline_collides: true}
