# Issue 7: a pocket of discs between the start and the goal: a local minimum APF cannot leave,
# and a random-walk escape (Barraquand and Latombe).
title: "A trap made of discs, and a random-walk escape"
workspace: [0, 10, 0, 10]
goal: [8.5, 5]
obstacles:
  - {center: [6, 3.8], radius: 0.25}
  - {center: [6, 4.2], radius: 0.25}
  - {center: [6, 4.6], radius: 0.25}
  - {center: [6, 5.0], radius: 0.25}
  - {center: [6, 5.4], radius: 0.25}
  - {center: [6, 5.8], radius: 0.25}
  - {center: [6, 6.2], radius: 0.25}
  - {center: [5.6, 3.8], radius: 0.25}
  - {center: [5.2, 3.8], radius: 0.25}
  - {center: [4.8, 3.8], radius: 0.25}
  - {center: [5.6, 6.2], radius: 0.25}
  - {center: [5.2, 6.2], radius: 0.25}
  - {center: [4.8, 6.2], radius: 0.25}
robot:
  model: integrator
  start: {position: [1.5, 5.05]}
potential:
  attractive: {shape: quadratic, weight: 1}
  repulsive: {shape: inverse, weight: 0.05}
simulation: {dt: 0.01, steps: 3000}
figure:
  caption: >-
    Thirteen discs form a pocket open towards the start. Following −∇U the single integrator runs
    into it and stalls at the minimum inside (left). With a random-walk escape the stalled robot
    drives in random directions, each walk twice as long as the last and never into a disc, until
    it is far enough out for −∇U to take it round the pocket to the goal (right; seed 1, three
    walks).
  show: [obstacles, goal, start, end, path]
  vary:
    key: simulation.escape
    values: [{method: none}, {method: random_walk, speed: 2}]
    labels: ["following −∇U", "with a random-walk escape"]
    layout: panels
    columns: 2
  size: [1200, 640]
  formats: [png, svg, pdf]
