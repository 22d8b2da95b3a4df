# A tall box is slid across the table onto the middle of the sweep and left there for good: the local re-plan finds
# no way around it within its region, a wider one goes over it (escalation, docs/avoidance.md).
name: resting-box
description: "a tall box is slid onto the middle of the path at 1.3 s and stays: only a wider re-plan passes"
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
  - name: box
    box: {size: [0.25, 0.25, 0.45], position: [0.73, 0.72, 0.045]}
    motion:
      - {t: 0, offset: [0.253, 0.31, 0]}
      - {t: 0.5, offset: [0.253, 0.31, 0]}
      - {t: 1.3, offset: [0, 0, 0]}
safe_distance: 0.10
duration: 12
seed: 1
expect: {feasible: true, baseline_collides: true}
