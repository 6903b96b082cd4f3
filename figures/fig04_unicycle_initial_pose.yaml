# Reference report, Question 3.3, Figure 4.
title: "Unicycle: initial pose and gradient field"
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
    Figure 4: The unicycle's initial pose (start (2, 1), v0 = 1 m/s, θ0 = π/4) relative to
    the obstacle at (4, 4), the goal and the gradient field.
  show: [field, obstacles, goal, start, pose]
  formats: [png, svg, pdf]
