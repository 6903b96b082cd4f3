# Issue 7: the report's beta = 20 alpha case (Figures 6-7), the goal nonreachable with an obstacle
# nearby (GNRON), and Ge and Cui's remedy.
title: "GNRON: the goal held off by a nearby obstacle, and Ge and Cui's remedy"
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
figure:
  caption: >-
    The single integrator of the β = 20α case for 10 s with three repulsions of the same weight.
    The lab's 1/|d| and Khatib's FIRAS (influence 2 m, which reaches past the goal) both move the
    minimum of U off the goal (the triangle), and the robot stalls there: 1.3 m and 0.29 m away.
    Ge and Cui multiply FIRAS by |p − g|², which vanishes at the goal, so the goal is the minimum
    again and the robot reaches it. Each field also has a saddle behind the obstacle (the cross).
  show: [field, obstacles, goal, start, end, path, critical_points]
  vary:
    key: potential.repulsive
    values:
      - {shape: inverse, weight: 20}
      - {shape: khatib, weight: 20, influence: 2}
      - {shape: ge_cui, weight: 20, influence: 2, exponent: 2}
    labels: ["the lab's 1/|d|", "Khatib's FIRAS", "Ge and Cui"]
    layout: panels
    columns: 3
  size: [1500, 620]
  formats: [png, svg, pdf]
