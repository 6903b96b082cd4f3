# Issue 7: the report's Figure 5 scenario for 10 s: the lab's unicycle circles the goal before it
# stops; the saturated and offset-point controllers do not.
title: "Circling the goal: the lab's unicycle controller and two remedies"
workspace: [0, 10, 0, 10]
goal: [6, 6]
obstacles:
  - {center: [4, 4], radius: 0}
robot:
  model: unicycle
  start: {position: [2, 1], speed: 1, heading: 0.7853981633974483}
  gains: {speed: 1, heading: 10}
potential:
  attractive: {shape: quadratic, weight: 1}
  repulsive: {shape: inverse, weight: 1}
simulation: {dt: 0.01, steps: 1000}
figure:
  caption: >-
    Figure 5's scenario (unicycle, K₁ = 1, K₂ = 10, α = β = 1, dt = 0.01 s) given 10 s. The lab's
    controller keeps the speed of −∇U while it turns, so
    the robot overshoots and circles the goal four and a half times before it settles. Capping the speed at
    1 m/s, scaling it down while the heading is off and parking within 0.1 m of the goal
    (saturated) gets there with half a turn; steering a point 5 cm ahead of the axle (offset
    point) makes less than half a turn.
  show: [field, obstacles, goal, start, end, path]
  parameters: false
  vary:
    key: robot
    values:
      - {model: unicycle, start: {position: [2, 1], speed: 1, heading: 0.7853981633974483},
         gains: {speed: 1, heading: 10}}
      - {model: unicycle, start: {position: [2, 1], speed: 1, heading: 0.7853981633974483},
         gains: {speed: 1, heading: 10}, controller: saturated, limits: {speed: 1, turn_rate: 6},
         dead_band: 0.1}
      - {model: unicycle, start: {position: [2, 1], speed: 1, heading: 0.7853981633974483},
         gains: {speed: 1, heading: 10}, controller: offset_point,
         limits: {speed: 1, turn_rate: 6}, offset: 0.05}
    labels: ["the lab's controller", "saturated", "offset point"]
    layout: panels
    columns: 3
  size: [1500, 620]
  formats: [png, svg, pdf]
