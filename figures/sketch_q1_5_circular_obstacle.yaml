# Reference report, Question 1.5: the sketch "Figure 1 when the obstacle is considered as circular".
# A diagram, not a run: the obstacle layer draws the disc and figure.annotations the geometry.
title: "Question 1.5: the distance to a circular obstacle"
workspace: [0.9, 6.5, 0.8, 3.9]
goal: [5.6, 3.7]
obstacles:
  - {center: [2.2, 2.0], radius: 1.0}
robot:
  model: integrator
  start: {position: [5.0, 3.4]}
potential:
  attractive: {shape: quadratic, weight: 1}
  repulsive: {shape: inverse, weight: 1}
simulation: {dt: 0.01, steps: 10}
figure:
  caption: >-
    Sketch for Question 1.5, the obstacle considered as circular: a disc centred at P_obs with
    radius R_obs. The point of its rim nearest to the robot at P lies on the line from P_obs to P,
    so the vector from that point to the robot is d_obs = (P − P_obs) / ‖P − P_obs‖ ·
    (‖P − P_obs‖ − R_obs): it points away from the obstacle, towards the robot.
  show: [obstacles]
  size: [640, 400]
  axes: false
  legend: none
  parameters: false
  formats: [png, svg, pdf]
  annotations:
    - {dimension: {from: [2.2, 2.0], to: [1.4929, 1.2929]}, label: "R_{obs}", side: below_right,
       color: "#ffffff"}
    - {point: [2.2, 2.0], label: "P_{obs}", side: above_left, color: "#ffffff"}
    - {arrow: {from: [2.2, 2.0], to: [4.93, 3.365]}, label: "P − P_{obs}", label_at: [4.1, 2.95],
       side: above_left, color: "#0072b2"}
    - {point: [3.0944, 2.4472]}
    - {arrow: {from: [2.75, 3.3], to: [3.06, 2.53]}, label: "nearest point of the rim",
       label_at: tail, side: above}
    - {dimension: {from: [3.0944, 2.4472], to: [5.0, 3.4], offset: -0.35}, label: "d_{obs}",
       color: "#d55e00"}
    - {point: [5.0, 3.4], label: "P (robot)", side: right, mark: robot}
