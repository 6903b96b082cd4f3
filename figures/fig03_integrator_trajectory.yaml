# Reference report, Question 2.4 (Figures 1-3): single integrator, point obstacle at (4, 4).
title: Single integrator, point obstacle at (4, 4)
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
