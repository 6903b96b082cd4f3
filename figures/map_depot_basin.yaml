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
    The conic pull and FIRAS of the aisle run for an integrator of radius 0.25 m, from each of 200 ×
    200 starts over the shelves, 30 s each, each step kept under half its clearance; white cells are
    starts where the robot does not fit, left out of the shares. Starts in the open reach the end of
    the aisle. Those that enter the aisle, or the space below the shelves, from the left are caught,
    and end oscillating: at the post in the aisle at (22.6, 4.0), which the integrator, without the
    unicycle's momentum, cannot pass, and in the gap between the last shelves at (25.4, 3.3). Small
    patches stall near (22.2, 2.8), below the post, and at the first shelf's corner near (17, 6),
    and the starts above the bar at (28, 11.3) stall against it, straight above the goal. The
    scanned shelves are not closed: their free inner cells count as starts, and most of those
    oscillate in place.
  formats: [png, svg, pdf]
