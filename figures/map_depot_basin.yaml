# Issue 18: which starts of the depot reach the end of the aisle.
title: "The depot: where the end of the aisle can be reached from"
workspace: [14, 29.5, 0, 15.5]
map: {file: maps/depot.yaml}
goal: [28.5, 4.4]
robot:
  model: integrator
  radius: 0.25
  start: {position: [16, 4.4]}
potential:
  attractive: {shape: conic, weight: 1}
  repulsive: {shape: khatib, weight: 0.01, influence: 0.3}
simulation: {dt: 0.02, steps: 1500, max_step_fraction: 0.5}
basin: {grid: 200}
figure:
  caption: >-
    The same field for an integrator of radius 0.25 m from each of 200 × 200 starts over the
    shelves, 30 s each, each step kept under half its clearance; white cells are starts where the
    robot does not fit. Starts in the open reach the end of the aisle. Those that enter the aisle
    or the space below the shelves from the left are caught: at the post in the aisle (22.6, 4.0),
    which the integrator, without the unicycle's momentum, cannot pass, and in the gaps between
    the last shelves, where they stay oscillating. Starts above the bar at (28, 11.3) stall against
    it, straight above the goal.
  formats: [png, svg, pdf]
