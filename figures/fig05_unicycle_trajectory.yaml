# Reference report, Question 3.3 (Figures 4-5): unicycle, point obstacle at (4, 4),
# start (2, 1) with v0 = 1 and theta0 = pi/4.
title: Unicycle, point obstacle at (4, 4)
workspace: [0, 10, 0, 10]
goal: [6, 6]
obstacles:
  - {center: [4, 4], radius: 0}
robot:
  model: unicycle
  start: {position: [2, 1], speed: 1, heading: 0.7853981633974483}
  gains: {speed: 1, heading: 10}
potential:
  attractive: {shape: quadratic, weight: 1}
  repulsive: {shape: inverse, weight: 1}
simulation: {dt: 0.01, steps: 299}
