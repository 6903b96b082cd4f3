# Issue 6: the worst case over start headings: a start counts as safe only if every heading is.
title: "Unicycle, two discs: worst case over 8 start headings (10 s)"
workspace: [0, 10, 0, 10]
goal: [6, 6]
obstacles:
  - {center: [4, 4], radius: 0.2}
  - {center: [6, 4], radius: 0.2}
robot:
  model: unicycle
  start: {position: [2, 1], speed: 1, heading: 0.7853981633974483}
  gains: {speed: 1, heading: 10}
potential:
  attractive: {shape: quadratic, weight: 1}
  repulsive: {shape: inverse, weight: 1}
simulation: {dt: 0.01, steps: 1000, goal_tolerance: 0.25}
basin: {grid: 120, headings: 8}
figure:
  caption: >-
    Figure 10's scenario over 10 s, each of 120 × 120 starts tried with 8 headings (every 45°) at
    1 m/s and coloured by the worst of them (arrival within 0.25 m, as the minimum of U lies
    0.18 m off the goal). Starts beside a disc collide for some heading, and so do the stripes to
    the lower left, from which one of the eight headings aims the robot at the first disc.
  formats: [png, svg, pdf]
