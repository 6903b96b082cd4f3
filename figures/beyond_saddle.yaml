# Issue 7: the collinear saddle of Question 2.4 (an obstacle on the start-goal line) and a vortex.
title: "The saddle in front of an obstacle on the start–goal line, and a vortex"
workspace: [0, 10, 0, 10]
goal: [6, 6]
obstacles:
  - {center: [4, 3.5], radius: 0.3}
robot:
  model: integrator
  start: {position: [2, 1]}
potential:
  attractive: {shape: quadratic, weight: 1}
  repulsive: {shape: khatib, weight: 2, influence: 1.5}
simulation: {dt: 0.01, steps: 600}
figure:
  caption: >-
    A disc of radius 0.3 m on the line from the start to the goal, with Khatib's FIRAS. On the line
    the attraction and the repulsion are exactly opposed: the robot runs into the saddle in front
    of the disc, is held there until rounding errors tip it off to one side, and has not reached
    the goal when the 6 s end. A vortex term (FIRAS turned a quarter round
    the disc, towards the goal) turns the same push into a slide round the disc, and the robot
    reaches the goal.
  show: [field, obstacles, goal, start, end, path]
  vary:
    key: potential.vortex
    values: [{weight: 0, influence: 1.5}, {weight: 2, influence: 1.5}]
    labels: ["FIRAS alone", "FIRAS and a vortex"]
    layout: panels
    columns: 2
  size: [1200, 640]
  formats: [png, svg, pdf]
