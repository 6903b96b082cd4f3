# Beyond the reference report: why the goal of Figures 6-7 is unreachable, seen in the potential.
title: "Potential landscape, β = 20α, obstacle at (5, 5)"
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
  caption: >-
    The potential U of Figures 6-7 (log scale, with contour lines): with β = 20α the
    repulsion of the obstacle at (5, 5) lifts the goal out of the valley; the only minimum (the
    triangle) lies 1.3 m beyond it, where the robot ends up circling, and behind the obstacle
    the valley's rim dips to a saddle (the cross).
  show: [potential, contours, field, obstacles, goal, start, end, path, critical_points]
  field: {spacing: 0.5}
  formats: [png, svg, pdf]
