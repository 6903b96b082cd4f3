# Issue 18: a start straight behind a pillar of the TurtleBot3 world: the flat face of the
# pillar's cells holds the robot in a local minimum, and a vortex slides it round.
title: "The TurtleBot3 world: a local minimum at a pillar, and a vortex"
workspace: [-3, 3, -3, 3]
map: {file: maps/tb3_sandbox.yaml}
goal: [2.0, 0]
robot:
  model: integrator
  radius: 0.105
  start: {position: [-2.3, 0]}
potential:
  attractive: {shape: conic, weight: 1}
  repulsive: {shape: khatib, weight: 0.02, influence: 0.3}
simulation: {dt: 0.01, steps: 1500, collision: swept}
figure:
  caption: >-
    A start straight behind the pillars, the goal across the arena. With FIRAS alone (a) the
    integrator of the TurtleBot3's radius stops 0.19 m in front of the first pillar after 0.85 s:
    the pillar's cells meet it with a flat face, whose push points straight back along the pull,
    so the stop is a true local minimum (|∇U| below 1e-14), not a saddle that rounding could tip.
    A vortex of the same range (b) turns that push a quarter round the pillar, towards the goal, and
    the robot slides past the pillars and reaches the goal.
  show: [field, obstacles, goal, start, end, path]
  vary:
    key: potential.vortex
    values: [{weight: 0, influence: 0.3}, {weight: 0.05, influence: 0.3}]
    labels: ["FIRAS alone", "FIRAS and a vortex"]
    layout: panels
    columns: 2
  size: [1200, 640]
  formats: [png, svg, pdf]
