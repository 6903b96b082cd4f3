# Reference report, Question 4.2: the effect of the obstacle's radius.
title: "Unicycle: disc radius varied"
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
    Question 4.2 study: the unicycle around a disc at (5, 5) of radius 0.1, 0.2 and 0.5. A larger
    radius means a wider detour and a greater distance kept from the centre; a smaller one a more
    direct path.
  show: [obstacles, goal, start, end, path]
  vary:
    key: obstacles[0].radius
    values: [0.1, 0.2, 0.5]
    labels: ["R = 0.1 m", "R = 0.2 m", "R = 0.5 m"]
    layout: overlay
  formats: [png, svg, pdf]
