# Issue 6: the reference report's Figure 7 scenario (unicycle, beta = 20 alpha) for every start.
title: "Unicycle, β = 20α: outcome by start point"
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
simulation: {dt: 0.01, steps: 1000}
basin: {grid: 200}
figure:
  caption: >-
    Basin map of Figure 7's scenario: the unicycle (v0 = 1 m/s, θ0 = π/4) from the centre of
    each of 200 × 200 cells, 10 s each. No start reaches the goal; the robots end at the
    displaced minimum, still or circling it.
  formats: [png, svg, pdf]
