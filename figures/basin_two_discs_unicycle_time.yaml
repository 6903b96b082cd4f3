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
    Figure 10's scenario given 10 s: each start shaded by when the robot first came within 0.25 m
    of the goal (the discs move the minimum of U 0.18 m off the goal, so no run settles within
    the lab's 0.1 m). Starts below the discs take longest, about 3 s, as the robot swings round
    them; starts on the diagonal towards the first disc run into it at full speed.
  formats: [png, svg, pdf]
