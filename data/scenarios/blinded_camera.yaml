# A box held right before the camera's lens (0.16 m, inside the Kinect V2's 0.5 m minimum range, so its pixels
# return nothing) hides most of the view from 0.8 s to 4.5 s, while the default demo's forearm reaches into the
# sweep behind it: every frame of that time is blind and the arm must stop until the workspace is seen again.
name: blinded-camera
description: a box before the lens hides most of the view while a forearm reaches into the sweep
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
    capsule: {radius: 0.045, a: [0.842, 0.804, 0.28], b: [0.572, 0.615, 0.28]}
    motion:
      - {t: 0.0, offset: [1.065, 0.746, 0.0]}
      - {t: 0.3, offset: [1.065, 0.746, 0.0]}
      - {t: 1.5, offset: [0.0, 0.0, 0.0]}
      - {t: 6.0, offset: [0.0, 0.0, 0.0]}
      - {t: 7.5, offset: [1.065, 0.746, 0.0]}
  # Facing the camera (the optical frame's rotation), 0.16 m along its axis, outside the workspace box; 3 m above
  # (behind the camera) before and after.
  - name: box-before-lens
    box: {size: [0.213, 0.169, 0.01], position: [1.1368, -0.5007, 1.1916],
          rotation: [0.879231, 0.256033, -0.112323, -0.385725]}
    motion:
      - {t: 0.0, offset: [0, 0, 3]}
      - {t: 0.75, offset: [0, 0, 3]}
      - {t: 0.8, offset: [0, 0, 0]}
      - {t: 4.5, offset: [0, 0, 0]}
      - {t: 4.55, offset: [0, 0, 3]}
safe_distance: 0.10
duration: 14.0
seed: 1
expect: {feasible: true, baseline_collides: true}
