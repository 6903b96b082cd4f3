# Reference report, Question 3.4, redone as a sweep over beta / alpha.
title: "Unicycle: how far from the goal the robot ends as β/α grows"
workspace: [0, 10, 0, 10]
goal: [6, 6]
obstacles:
  - {center: [5, 5], radius: 0}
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
    potential.repulsive.weight: [0.5, 1, 2, 3, 5, 7, 10, 14, 20]
  metric: final_distance
figure:
  caption: >-
    Question 3.4 as a sweep: the unicycle with the obstacle at (5, 5), α = 1 and β from 0.5 to
    20, after the lab's 299 steps. Beyond β = 1 the final distance to the goal grows with β: the
    repulsion moves the minimum of U away from the goal, which is unreachable well before
    β = 20. (Below β = 1 the robot is still circling the goal when the steps end.)
  formats: [png, svg, pdf]
