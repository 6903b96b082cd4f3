# Reference report, Question 4.2, Figure 9.
title: Unicycle, disc of radius 0.2 at (5, 5)
workspace: [0, 10, 0, 10]
goal: [6, 6]
obstacles:
  - {center: [5, 5], radius: 0.2}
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
    Figure 9: The robot's trajectory around the circular obstacle: the repulsion acts on the
    distance to the rim, so the detour is larger than for a point obstacle, while start and end
    stay the same.
  show: [field, obstacles, goal, start, end, path, pose]
  inset: {region: [5.3, 7.1, 5.2, 7.0], corner: upper_left}   # the circling at the goal, magnified
  formats: [png, svg, pdf]
