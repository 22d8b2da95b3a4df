# The crossing forearm, seen by a much worse camera: four times the Kinect V2 depth noise, 10 % dropped pixels.
name: noisy-camera
description: "crossing forearm seen through 4x depth noise and 10 % dropout"
robot: baxter_left
start: [-0.75, -0.2, 0.0, 0.6, 0.0, 1.1, 0.0]
goal:  [0.55, -0.2, 0.0, 0.6, 0.0, 1.1, 0.0]
speed_scale: 0.3
camera: {position: [1.2, -0.6, 1.3], look_at: [0.5, 0.5, 0.1], rate: 30, noise: {scale: 4.0, dropout: 0.10}}
workspace: {min: [-0.3, -0.6, -0.3], max: [1.4, 1.5, 1.1]}
static:
  - name: table
    box: {size: [1.0, 1.7, 0.05], position: [0.75, 0.35, -0.205]}
  - name: torso
    box: {size: [0.3, 0.28, 0.9], position: [-0.1, 0.0, 0.25]}
obstacles:
  - name: forearm
    capsule: {radius: 0.045, a: [0.77, 0.895, 0.26], b: [0.525, 0.674, 0.26]}
    motion:
      - {t: 0, offset: [0.966, 0.87, 0]}
      - {t: 0.3, offset: [0.966, 0.87, 0]}
      - {t: 1.5, offset: [0, 0, 0]}
      - {t: 6, offset: [0, 0, 0]}
      - {t: 7.5, offset: [0.966, 0.87, 0]}
safe_distance: 0.10
duration: 12
seed: 1
expect: {feasible: true, baseline_collides: true}
