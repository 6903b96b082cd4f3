# Reference report, Question 3.4: the trajectory as β/α grows.
title: "Unicycle: repulsion weight β varied (α = 1)"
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
  repulsive: {shape: inverse, weight: 1}
simulation: {dt: 0.01, steps: 299}
figure:
  caption: >-
    Question 3.4 study: the unicycle with the obstacle at (5, 5) for β = 1, 5, 10 and 20 (α = 1).
    The larger β, the wider the detour and the farther from the goal the robot is held.
  show: [obstacles, goal, start, end, path]
  vary:
    key: potential.repulsive.weight
    name: β
    values: [1, 5, 10, 20]
    layout: overlay
  formats: [png, svg, pdf]
