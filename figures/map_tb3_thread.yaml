# Issue 18: the TurtleBot3 world of Nav2's simulations (maps/tb3_sandbox.yaml), with a robot the
# size of a TurtleBot3 Burger and its speed limits.
title: "The TurtleBot3 world: a unicycle threads the pillars"
workspace: [-3, 3, -3, 3]
map: {file: maps/tb3_sandbox.yaml}
goal: [2.2, -0.55]
robot:
  model: unicycle
  radius: 0.105
  start: {position: [-2.3, 0.55], speed: 0, heading: 0}
  controller: saturated
  limits: {speed: 0.22, turn_rate: 2.84}
potential:
  attractive: {shape: conic, weight: 1}
  repulsive: {shape: khatib, weight: 0.02, influence: 0.3}
simulation: {dt: 0.01, steps: 6000, collision: swept, stop_at_goal: true}
figure:
  caption: >-
    The TurtleBot3 world of Nav2's simulations, a 384 × 384 map of 5 cm cells (dark: occupied,
    grey: unknown, here counted as occupied), with a unicycle the size of a TurtleBot3 Burger
    (radius 0.105 m, drawn to scale at the start and end; the band is the ground its body sweeps)
    and its limits of 0.22 m/s and 2.84 rad/s. The conic pull and Khatib's FIRAS, measured from the
    robot's rim to the nearest occupied cell, take it between the pillars from (−2.3, 0.55) to the
    goal at (2.2, −0.55): it arrives after 25.9 s and 5.24 m, its rim never closer than 0.107 m to an
    occupied cell.
  show: [field, obstacles, goal, start, end, path, footprint]
  formats: [png, svg, pdf]
