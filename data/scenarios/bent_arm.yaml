# A person at the far edge of the table leans in: the forearm slides onto the table under the sweep (11 cm below the
# gripper) and the upper arm rises to the shoulder outside the table. The bent arm is concave: its hull reaches up
# into the sweep, the arm itself stays below it.
name: bent-arm
description: "a bent arm rests its forearm on the table under the sweep: concave, its hull reaches the path"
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
    capsule: {radius: 0.035, a: [0.544, 0.652, -0.145], b: [0.838, 0.892, -0.145]}
    motion:
      - {t: 0, offset: [0.387, 0.317, 0]}
      - {t: 0.2, offset: [0.387, 0.317, 0]}
      - {t: 1.2, offset: [0, 0, 0]}
  - name: upper_arm
    capsule: {radius: 0.05, a: [0.838, 0.892, -0.145], b: [1.109, 1.114, 0.37]}
    motion:
      - {t: 0, offset: [0.387, 0.317, 0]}
      - {t: 0.2, offset: [0.387, 0.317, 0]}
      - {t: 1.2, offset: [0, 0, 0]}
safe_distance: 0.10
duration: 12
seed: 1
expect: {feasible: true, baseline_collides: false}
