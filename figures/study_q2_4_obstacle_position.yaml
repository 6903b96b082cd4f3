# Reference report, Question 2.4: the robot's behaviour as the obstacle's position changes.
title: "Single integrator: the obstacle moved"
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
  caption: >-
    Question 2.4 study: the single integrator with the point obstacle at four positions. Off the
    start-goal line the robot veers to the side away from the obstacle; exactly on the line (4,
    3.5) it meets the saddle of the field head on.
  show: [field, obstacles, goal, start, end, path]
  vary:
    key: obstacles[0].center
    name: obstacle
    values: [[4, 4], [4, 3.5], [3, 3], [5, 5]]
    labels: ["obstacle at (4, 4)", "at (4, 3.5), on the line", "at (3, 3)", "at (5, 5)"]
    layout: panels
    columns: 2
  formats: [png, svg, pdf]
