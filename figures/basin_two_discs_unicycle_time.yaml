# Issue 6: Figure 10's scenario, given 10 s and coloured by the time the goal was first reached.
title: "Unicycle, two discs: time to the goal from each start (10 s)"
workspace: [0, 10, 0, 10]
goal: [6, 6]
obstacles:
  - {center: [4, 4], radius: 0.2}
  - {center: [6, 4], radius: 0.2}
robot:
  model: unicycle
  start: {position: [2, 1], speed: 1, heading: 0.7853981633974483}
  gains: {speed: 1, heading: 10}
potential:
  attractive: {shape: quadratic, weight: 1}
  repulsive: {shape: inverse, weight: 1}
simulation: {dt: 0.01, steps: 1000, goal_tolerance: 0.25}
basin: {grid: 200, color: time}
figure:
  caption: >-
    Figure 10's scenario given 10 s: each reached start coloured by when the robot first came
    within 0.1 m of the goal. Given the time, most starts get there; the lobes of slow arrivals
    are the starts that first circle the goal.
  formats: [png, svg, pdf]
