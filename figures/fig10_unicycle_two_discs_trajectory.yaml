# Reference report, Question 4.3, Figure 10.
title: Unicycle, two discs at (4, 4) and (6, 4)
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
simulation: {dt: 0.01, steps: 299}
figure:
  caption: >-
    Figure 10: The trajectory with two circular obstacles at (4, 4) and (6, 4). The robot veers
    right of the first, left of the second, then heads for the goal and circles it; after the 299
    steps (2.99 s) it is still turning, 0.14 m from the goal, having first come within 0.1 m at
    2.87 s.
  show: [field, obstacles, goal, start, end, path, pose]
  inset: {region: [5.3, 7.1, 5.2, 7.0], corner: upper_left}   # the circling at the goal, magnified
  formats: [png, svg, pdf]
