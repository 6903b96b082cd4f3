# Reference report, Question 3.3, Figure 5.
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
figure:
  caption: >-
    Figure 5: The unicycle's path from its initial pose to the goal while avoiding the obstacle.
    It follows the integrator's route, then circles the goal as its heading chases the rapidly
    turning field; after the 299 steps it is still 0.19 m out.
  show: [field, obstacles, goal, start, end, path, pose]
  inset: {region: [5.4, 6.6, 5.4, 6.6], corner: upper_left}   # the circling at the goal, magnified
  formats: [png, svg, pdf]
