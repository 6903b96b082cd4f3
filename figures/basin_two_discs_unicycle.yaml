# Issue 6: the reference report's Figure 10 scenario for every start: the basin benchmark's map.
title: "Unicycle, two discs: outcome by start point after the lab's 299 steps"
workspace: [0, 10, 0, 10]
goal: [6, 6]
obstacles:
  - {center: [4, 4], radius: 0.2}
  - {center: [6, 4], radius: 0.2}
robot:
  model: unicycle
  start: {position: [2, 1], speed: 1, heading: 0.7853981633974483}
  gains: {speed: 1, heading: 10}
potential:
  attractive: {shape: quadratic, weight: 1}
  repulsive: {shape: inverse, weight: 1}
simulation: {dt: 0.01, steps: 299}
basin: {grid: 200}
figure:
  caption: >-
    Basin map of Figure 10's scenario over the lab's 2.99 s: the unicycle from the centre of each
    of 200 × 200 cells, all starting at 1 m/s heading π/4. Most runs are still on their way (grey)
    or circling the goal without closing in (orange). "Reached" only means within 0.1 m at the
    last step: the discs move the minimum of U 0.18 m off the goal, so a circling robot passes
    through the tolerance, as Figure 10's own run does. Starts on the diagonal below the first
    disc run into it at full speed.
  formats: [png, svg, pdf]
