# A scenario with a start of six joint values for a seven-joint arm: `veer simulate` must refuse it in one line.
name: bad-joint-count
robot: baxter_left
start: [0.0, -0.5, 0.0, 1.0, 0.0, 0.5]
goal:  [0.8, -0.3, 0.0, 0.9, 0.0, 0.9, 0.0]
camera: {position: [1.8, 0.3, 0.6], look_at: [0.6, 0.3, 0.0]}
obstacles: []
duration: 5
