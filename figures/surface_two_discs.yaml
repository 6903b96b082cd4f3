# A 3D view of the potential of fig10_unicycle_two_discs_trajectory.
title: "Potential surface, two discs at (4, 4) and (6, 4)"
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
  kind: surface
  caption: >-
    The potential of Figure 10 as a landscape: two towers, one per disc (their rims drawn at the
    cap), and the path threading between them down to the goal, where it circles.
  show: [contours, obstacles, goal, start, end, path]
  size: [1200, 900]
  view: {azimuth: -20, elevation: 50}
  formats: [png, svg, pdf]
