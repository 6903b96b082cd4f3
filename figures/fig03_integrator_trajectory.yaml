# Reference report, Question 2.4, Figure 3.
title: Single integrator, point obstacle at (4, 4)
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
    Figure 3: The trajectory of the robot when the obstacle is at (4, 4). The robot moves in a
    straight line toward the goal, veers to the right of the obstacle when its repulsion takes
    effect, and resumes a straight line to the goal.
  formats: [png, svg, pdf]
