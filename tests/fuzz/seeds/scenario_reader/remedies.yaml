# Schema corners figures/ leaves out: the navigation function, hybrid attraction, RK4, swept
# collisions, a step cap, stop at goal and a virtual-obstacle escape.
title: every remedy at once
workspace: [-5, 5, -5, 5]
goal: [0, 0]
obstacles:
  - {center: [2, 0], radius: 0.5}
  - {center: [-2, 1], radius: 0}
robot:
  model: integrator
  start: {position: [4, 0.1]}
potential:
  attractive: {shape: navigation_function, k: 3, bound: {center: [0, 0], radius: 5}}
simulation:
  dt: 0.05
  steps: 400
  goal_tolerance: 0.05
  stop_at_goal: true
  stall_gradient: 0.01
  stall_speed: 0.01
  outcome_window: 0.5
  oscillation_progress: 0.01
  safety_distance: 0.25
  integrator: rk4
  collision: swept
  max_step_fraction: 0.5
  escape: {method: virtual_obstacle, offset: 0.2, max_escapes: 3}
