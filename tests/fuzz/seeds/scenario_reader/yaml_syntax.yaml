# YAML that figures/ never uses: anchors, aliases, merge keys, tags, block scalars, quoting.
--- !!map
title: |
  a literal
  title, "quoted" and 'single'
workspace: &box [!!float 0, 1e1, -0.0, +10]
goal: &goal [6, 6]
obstacles:
  - &disc {center: [4, 4], radius: 2e-1}
  - <<: *disc
    center: [6, 4]
robot: {model: unicycle, start: {position: [2, 1], speed: 1, heading: 0.785}}
potential:
  attractive: {shape: conic, weight: 0.5}
  repulsive: {shape: ge_cui, weight: 1, influence: 1, exponent: 2}
figure:
  kind: surface
  show: [contours, obstacles, goal, start, end, path]
  view: {azimuth: 125, elevation: -90, projection: perspective}
  surface: {resolution: 10, cap: -1}
...
