# Reference report, Question 3.4, Figure 7.
title: Unicycle, β = 20α, point obstacle at (5, 5)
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
    Figure 7: With β = 20α the robot avoids the obstacle from much farther away. Because the
    obstacle is close to the goal, the repulsion stays dominant there and the goal is unreachable:
    the robot is carried past it toward the only minimum of U (the triangle), 1.3 m beyond the
    goal, and is still circling it, 1.4 m from the goal, when the 299 steps end; the cross is the
    saddle of U behind the obstacle. The lab's own Figure 7 swings wider and ends right of the
    goal, near (8.1, 6.0): its unicycle script adds the single obstacle a second time as its
    "obstacle 2", an effective β of 40. apfield counts the obstacle once.
  show: [field, obstacles, goal, start, end, path, pose, critical_points]
  formats: [png, svg, pdf]
