# Reference report, Question 2.4, Figure 1.
title: "Single integrator: initial position and gradient field"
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
    Figure 1: Mapping the robot's position relative to the obstacle, the goal and the gradient
    field. The initial position of the robot is the red circle, the point obstacle at (4, 4) is
    black, the goal green; the arrows give the direction of −∇U at each point.
  show: [field, obstacles, goal, start]
  formats: [png, svg, pdf]
