# A 3D view of the potential of fig07_unicycle_beta20_trajectory.
title: "Potential surface, β = 20α, obstacle at (5, 5)"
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
  repulsive: {shape: inverse, weight: 20}
simulation: {dt: 0.01, steps: 299}
figure:
  kind: surface
  caption: >-
    The potential of Figures 6-7: with β = 20α the obstacle's repulsion raises the ground around
    the goal, whose marker sits on the slope; the valley floor, the only minimum of U, lies 1.3 m
    beyond it, and the robot's path ends circling in that hollow. This is why the goal is
    unreachable. Behind the tower of the obstacle the rim of the valley dips to a saddle.
  show: [contours, obstacles, goal, start, end, path, critical_points]
  size: [1200, 900]
  view: {azimuth: 125, elevation: 38}
  formats: [png, svg, pdf]
