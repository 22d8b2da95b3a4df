# A hand comes down from above onto the arm's elbow region, close to the body, then lifts away.
name: elbow-from-above
description: "a hand comes down onto the upper arm near the shoulder"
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
    sphere: {radius: 0.06, center: [0.19, 0.37, 0.53]}
    motion:
      - {t: 0, offset: [0, 0, 0.9]}
      - {t: 0.4, offset: [0, 0, 0.9]}
      - {t: 1.3, offset: [0, 0, 0]}
      - {t: 5, offset: [0, 0, 0]}
      - {t: 6, offset: [0, 0, 0.9]}
safe_distance: 0.10
duration: 12
seed: 1
expect: {feasible: true, baseline_collides: true}
