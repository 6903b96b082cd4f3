# Reference report, Question 4.2, Figure 8.
title: "Unicycle, disc of radius 0.2 at (5, 5): initial pose and field"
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
figure:
  caption: >-
    Figure 8: The robot's initial pose relative to a circular obstacle of radius 0.2 at (5, 5) and
    the goal, over the gradient field computed from the distance to the obstacle's rim.
  show: [field, obstacles, goal, start, pose]
  formats: [png, svg, pdf]
