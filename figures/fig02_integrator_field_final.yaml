# Reference report, Question 2.4, Figure 2.
title: "Single integrator: final position and gradient field"
workspace: [0, 10, 0, 10]
goal: [6, 6]
obstacles:
  - {center: [4, 4], radius: 0}
robot:
  model: integrator
  start: {position: [2, 1]}
potential:
  attractive: {shape: quadratic, weight: 1}
  repulsive: {shape: inverse, weight: 1}
simulation: {dt: 0.01, steps: 299}
figure:
  caption: >-
    Figure 2: The final position of the single-integrator robot after it reached the goal, over
    the same gradient field.
  show: [field, obstacles, goal, end]
  formats: [png, svg, pdf]
