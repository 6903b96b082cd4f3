# Issue 7: the basin map of the beta = 20 alpha case with Ge and Cui's repulsion.
title: "β = 20α with Ge and Cui's repulsion: where the goal can be reached from"
workspace: [0, 10, 0, 10]
goal: [6, 6]
obstacles:
  - {center: [5, 5], radius: 0}
robot:
  model: integrator
  start: {position: [2, 1]}
potential:
  attractive: {shape: quadratic, weight: 1}
  repulsive: {shape: ge_cui, weight: 20, influence: 2, exponent: 2}
simulation: {dt: 0.01, steps: 1000}
basin: {grid: 100}
figure:
  caption: >-
    The basin map of the β = 20α case (compare the lab's, where every start stalls) with Ge and
    Cui's repulsion of the same weight: the single integrator from each of 100 × 100 starts, 10 s
    each. Every start reaches the goal but one line of them: the starts exactly on the line from
    the goal through the obstacle, behind it, which meet the saddle in front of the obstacle head
    on (the collinear saddle, which a vortex removes).
  formats: [png, svg, pdf]
