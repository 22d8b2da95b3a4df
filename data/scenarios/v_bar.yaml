# A V-shaped bar (two straight legs of 0.8 m meeting far from the robot) is carried in and held level outside the
# sweep at the height of the wrist, its two tips 18 cm beyond the start and the goal: nothing of it comes near the
# path, but its convex hull covers the middle of the sweep.
name: v-bar
description: "a V-shaped bar held outside the sweep: concave, its hull covers the path, the bar does not"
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
  - name: leg_start
    capsule: {radius: 0.02, a: [1.104, 0.113, 0.08], b: [1.113, 1.109, 0.08]}
    motion:
      - {t: 0, offset: [0.311, 0.252, 0]}
      - {t: 0.8, offset: [0, 0, 0]}
  - name: leg_goal
    capsule: {radius: 0.02, a: [0.137, 1.306, 0.08], b: [1.113, 1.109, 0.08]}
    motion:
      - {t: 0, offset: [0.311, 0.252, 0]}
      - {t: 0.8, offset: [0, 0, 0]}
safe_distance: 0.10
duration: 12
seed: 1
expect: {feasible: true, baseline_collides: false}
