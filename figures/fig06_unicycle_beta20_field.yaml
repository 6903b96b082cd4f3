# Reference report, Question 3.4, Figure 6.
title: "Unicycle, β = 20α: initial pose and gradient field"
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
figure:
  caption: >-
    Figure 6: The robot's initial pose relative to the obstacle at (5, 5), the goal and the
    gradient field with β = 20α. Near the goal the arrows point away from it: the
    repulsion dominates. They converge instead on the only minimum of U (the triangle), 1.3 m
    beyond the goal; the cross is the saddle of U behind the obstacle.
  show: [field, obstacles, goal, start, pose, critical_points]
  formats: [png, svg, pdf]
