# A 3D view of the potential of fig03_integrator_trajectory.
title: "Potential surface, point obstacle at (4, 4)"
workspace: [0, 10, 0, 10]
goal: [6, 6]
obstacles:
  - {center: [4, 4], radius: 0}
robot:
  model: integrator
  start: {position: [2, 1]}
potential:
  attractive: {shape: quadratic, weight: 1}
  repulsive: {shape: inverse, weight: 1}
simulation: {dt: 0.01, steps: 299}
figure:
  kind: surface
  caption: >-
    The potential U of Figures 1-3 as a landscape: the goal at the bottom of a bowl, the point
    obstacle a spike (U is infinite there; heights are log10 U clamped at the cap). The robot's
    path runs down the valley around the spike.
  show: [contours, obstacles, goal, start, end, path]
  size: [1200, 900]
  view: {azimuth: -37.5, elevation: 50}
  formats: [png, svg, pdf]
