# A person walks through the cell at 1.2 m/s, past the end of the table, 19 cm from the arm at its goal, while the
# arm arrives there: nothing to avoid, only a person to keep the separation from.
name: walk-past
description: "a person walks past the end of the table at 1.2 m/s while the arm arrives"
robot: baxter_left
start: [-0.75, -0.2, 0.0, 0.6, 0.0, 1.1, 0.0]
goal:  [0.55, -0.2, 0.0, 0.6, 0.0, 1.1, 0.0]
speed_scale: 0.3
camera: {position: [1.2, -0.6, 1.3], look_at: [0.5, 0.5, 0.1], rate: 30, noise: true}
workspace: {min: [-0.3, -0.6, -0.3], max: [1.4, 1.8, 1.1]}
static:
  - name: table
    box: {size: [1.0, 1.7, 0.05], position: [0.75, 0.35, -0.205]}
  - name: torso
    box: {size: [0.3, 0.28, 0.9], position: [-0.1, 0.0, 0.25]}
obstacles:
  - name: person
    capsule: {radius: 0.17, a: [0.25, 1.45, -0.6], b: [0.25, 1.45, 0.55]}
    motion:
      - {t: 0, offset: [1.35, 0, 0]}
      - {t: 1.5, offset: [1.35, 0, 0]}
      - {t: 3.33, offset: [-0.85, 0, 0]}
safe_distance: 0.10
duration: 10
seed: 1
expect: {feasible: true, baseline_collides: false}
