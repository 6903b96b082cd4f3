# Issue 18: Nav2's depot (maps/depot.yaml): a run down the aisle between two rows of shelves.
title: "The depot: down the aisle between the shelves"
map: {file: maps/depot.yaml}
goal: [28.5, 4.4]
robot:
  model: unicycle
  radius: 0.25
  start: {position: [11, 4.4], speed: 0, heading: 0}
  controller: saturated
  limits: {speed: 0.5, turn_rate: 2}
potential:
  attractive: {shape: conic, weight: 1}
  repulsive: {shape: khatib, weight: 0.01, influence: 0.3}
simulation: {dt: 0.01, steps: 8000, collision: swept, stop_at_goal: true}
figure:
  caption: >-
    Nav2's depot, a 604 × 307 map of 5 cm cells, shaded by the clearance the robot's rim would
    have there (the distance to the nearest occupied cell less the robot's radius; its 0 contour
    bounds where the robot fits), with contours every metre. A unicycle of radius 0.25 m
    (speed at most 0.5 m/s) follows the conic pull and FIRAS from (11, 4.4) down the aisle between
    the two rows of shelves. It weaves between them, squeezes past the post that stands in the
    aisle at (22.6, 4.0) with 2.6 mm to spare (APF keeps no margin of its own), and reaches the
    goal at (28.5, 4.4) after 45.4 s.
  show: [distance, obstacles, goal, start, end, path, footprint]
  size: [1200, 760]
  formats: [png, svg, pdf]
