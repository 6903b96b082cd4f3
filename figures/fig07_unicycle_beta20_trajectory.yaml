# Reference report, Question 3.4 (Figures 6-7): unicycle, beta = 20 alpha, point obstacle at
# (5, 5) close to the goal, which becomes unreachable.
title: Unicycle, beta = 20 alpha, point obstacle at (5, 5)
workspace: [0, 10, 0, 10]
goal: [6, 6]
obstacles:
  - {center: [5, 5], radius: 0}
robot:
  model: unicycle
  start: {position: [2, 1], speed: 1, heading: 0.7853981633974483}
  gains: {speed: 1, heading: 10}
potential:
  attractive: {shape: quadratic, weight: 1}
  repulsive: {shape: inverse, weight: 20}
simulation: {dt: 0.01, steps: 299}
