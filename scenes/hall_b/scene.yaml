# Hall B study: the scene, its changes, the robot and the study defaults, so every
# deltaseek command runs on it without flags. Defaults from docs/model.md
# sections 4 and 7 (candidate-pose room rectangle, start, route budget).
schema_version: 1
name: hall_b
manifest: nominal.yaml
scenario: changes.yaml
robot: ../robots/husky_a300_ur5e.yaml
study:
  room: [2.9, -6.2, 9.9, 6.3]   # x0 y0 x1 y1: candidate base positions, metres
  start: [6.4, 4.5]             # the robot starts at the nearest candidate position
  budget: 25.0                  # route budget, metres of drivable distance
