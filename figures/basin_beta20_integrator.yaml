# Issue 6: the reference report's beta = 20 alpha case (Figures 6 and 7) as a map of start points.
title: "Single integrator, β = 20α: where the goal can be reached from"
workspace: [0, 10, 0, 10]
goal: [6, 6]
obstacles:
  - {center: [5, 5], radius: 0}
robot:
  model: integrator
  start: {position: [2, 1]}
potential:
  attractive: {shape: quadratic, weight: 1}
  repulsive: {shape: inverse, weight: 20}
simulation: {dt: 0.01, steps: 1000}
basin: {grid: 200}
figure:
  caption: >-
    Basin map of the β = 20α case: the single integrator started from the centre of each of
    200 × 200 cells, 10 s each. No start reaches the goal: the repulsion of the point obstacle at
    (5, 5) moves the only minimum of U about 1.3 m beyond the goal, and every run stalls there. This is
    the report's "the goal becomes inaccessible" for every start at once.
  formats: [png, svg, pdf]
