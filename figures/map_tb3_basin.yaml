# Issue 18: which starts of the TurtleBot3 world reach a goal across the arena.
title: "The TurtleBot3 world: where the goal can be reached from"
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
simulation: {dt: 0.02, steps: 750, max_step_fraction: 0.5}
basin: {grid: 200}
figure:
  caption: >-
    The integrator of the TurtleBot3's radius from each of 200 × 200 starts, 15 s each, under the conic
    pull and Khatib's FIRAS (the field of the stall figure's panel a), each step kept under half
    its clearance. White cells are
    starts where the robot does not fit; they are left out of the shares. Behind each pillar in the
    goal's row the starts stall at the flat face of the pillar in front of them; two thin lines of
    starts lead onto saddles beside the pillars at (1.1, ±1.1), and a short one ends oscillating
    against the pillar at (−1.1, 1.1). Nearly all the rest, 94.6 % of the starts,
    reach the goal.
  formats: [png, svg, pdf]
