# Issue 7: the basin map of Figure 10's scenario with the saturated controller.
title: "Two discs, the saturated controller: outcome by start point (10 s)"
workspace: [0, 10, 0, 10]
goal: [6, 6]
obstacles:
  - {center: [4, 4], radius: 0.2}
  - {center: [6, 4], radius: 0.2}
robot:
  model: unicycle
  start: {position: [2, 1], speed: 1, heading: 0.7853981633974483}
  gains: {speed: 1, heading: 10}
  controller: saturated
  limits: {speed: 1, turn_rate: 6}
  dead_band: 0.2
potential:
  attractive: {shape: quadratic, weight: 1}
  repulsive: {shape: inverse, weight: 1}
simulation: {dt: 0.01, steps: 1000, goal_tolerance: 0.25}
basin: {grid: 100}
figure:
  caption: >-
    Figure 10's scenario with the saturated controller (speed capped at 1 m/s and scaled down while
    the heading is off, parking within 0.2 m of the goal), from each of 100 × 100 starts over 10 s,
    arrival within 0.25 m as in the lab's own 10-second map. All but three of the starts outside
    the discs park at the goal; the lab's stripe of starts that run into the first disc at full
    speed is gone, because the capped speed falls while the robot turns towards −∇U.
  formats: [png, svg, pdf]
