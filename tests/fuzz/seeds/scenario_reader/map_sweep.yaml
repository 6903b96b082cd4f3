# A sweep on a map: every run shares the map read once; the unknown cells' treatment, the robot's
# radius and a polygon are swept.
workspace: [0, 5, 0, 5]
map: {file: maps/room.yaml}
goal: [4.2, 2.5]
obstacles:
  - {polygon: [[3.2, 1.2], [3.6, 1.2], [3.6, 1.8]]}
robot: {model: integrator, start: {position: [0.8, 0.8]}}
sweep:
  set:
    map.unknown: [occupied, free]
    robot.radius: "0:0.2:3"
    obstacles[0].polygon: [[[3.2, 1.2], [3.6, 1.2], [3.6, 1.8]], [[3.6, 1.8], [3.6, 1.2], [3.2, 1.2]]]
  metric: least_clearance
