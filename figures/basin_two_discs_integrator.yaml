# Issue 6: the two discs of Figure 10 with the single integrator: the saddle points behind them.
title: "Single integrator, two discs: time to the goal by start point"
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
    The single integrator with Figure 10's two discs, 10 s from each of 200 × 200 starts, shaded
    by the time to come within 0.25 m of the goal (the discs move the minimum of U 0.18 m off the
    goal, so no run settles within the lab's 0.1 m). Every start but a few beside the discs gets
    there; the bright lines are the starts behind a disc as seen from the goal, where the robot
    meets the field's saddle head on and is held there before it slips past.
  formats: [png, svg, pdf]
