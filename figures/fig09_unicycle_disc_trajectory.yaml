# Reference report, Question 4.2 (Figures 8-9): unicycle, a disc obstacle of radius 0.2 at
# (5, 5); the repulsion acts on the distance to the disc's rim.
title: Unicycle, disc of radius 0.2 at (5, 5)
workspace: [0, 10, 0, 10]
goal: [6, 6]
obstacles:
  - {center: [5, 5], radius: 0.2}
robot:
  model: unicycle
  start: {position: [2, 1], speed: 1, heading: 0.7853981633974483}
  gains: {speed: 1, heading: 10}
potential:
  attractive: {shape: quadratic, weight: 1}
  repulsive: {shape: inverse, weight: 1}
simulation: {dt: 0.01, steps: 299}
