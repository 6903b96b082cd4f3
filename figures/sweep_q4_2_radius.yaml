# Reference report, Question 4.2, redone as a sweep over the disc's radius.
title: "Unicycle: clearance kept as the disc grows"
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
sweep:
  set:
    obstacles[0].radius: "0.1:0.8:8"
  metric: least_clearance
figure:
  caption: >-
    Question 4.2 as a sweep: the unicycle around a disc at (5, 5) of radius 0.1 to 0.8 m. The
    larger the disc, the closer the robot passes to its rim, from 0.29 m at R = 0.1 m to 0.10 m
    at R = 0.8 m: the repulsion depends only on the distance to the rim, so a bigger disc does not
    push harder, it only reaches farther into the robot's way.
  formats: [png, svg, pdf]
