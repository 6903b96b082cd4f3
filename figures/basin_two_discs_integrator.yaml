# Issue 6: the two discs of Figure 10 with the single integrator: the saddle points behind them.
title: "Single integrator, two discs: outcome by start point"
workspace: [0, 10, 0, 10]
goal: [6, 6]
obstacles:
  - {center: [4, 4], radius: 0.2}
  - {center: [6, 4], radius: 0.2}
robot:
  model: integrator
  start: {position: [2, 1]}
potential:
  attractive: {shape: quadratic, weight: 1}
  repulsive: {shape: inverse, weight: 1}
simulation: {dt: 0.01, steps: 1000, goal_tolerance: 0.25}
basin: {grid: 200, color: time}
figure:
  caption: >-
    Basin map of the single integrator with Figure 10's two discs, 10 s from each of 200 × 200
    starts. Almost every start reaches the goal; the exceptions lie on the lines from the goal
    through each disc, behind it, where the robot meets the saddle of the field head on.
  formats: [png, svg, pdf]
