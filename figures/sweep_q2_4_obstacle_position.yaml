# Reference report, Question 2.4, redone as a sweep: the point obstacle slid across the
# start-goal line.
title: "Single integrator: the obstacle slid across the start–goal line"
workspace: [0, 10, 0, 10]
goal: [6, 6]
obstacles:
  - {center: [4, 3.5], radius: 0}
robot:
  model: integrator
  start: {position: [2, 1]}
potential:
  attractive: {shape: quadratic, weight: 1}
  repulsive: {shape: inverse, weight: 1}
simulation: {dt: 0.01, steps: 299}
sweep:
  set:
    obstacles[0].center: "[3, 3.5]:[5, 3.5]:11"
  metric: final_distance
figure:
  caption: >-
    Question 2.4 as a sweep: the point obstacle moved along y = 3.5 from x = 3 to x = 5, across
    the start–goal line at (4, 3.5). Off the line the robot slips past the obstacle on the far
    side and reaches the goal; exactly on the line it is held at the field's saddle in front of
    the obstacle for 2.3 s before it slips past, and is still 1.4 m from the goal when the 299
    steps end.
  formats: [png, svg, pdf]
