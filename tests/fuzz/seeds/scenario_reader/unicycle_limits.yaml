# A unicycle with every limit, the offset-point controller, hybrid attraction, Khatib's repulsion
# with a vortex, a random-walk escape, and a figure with every option figures/ leaves at its default.
workspace: [0, 10, 0, 10]
goal: [8, 8]
obstacles: [{center: [5, 5], radius: 1}]
robot:
  model: unicycle
  start: {position: [1, 1], speed: 0, heading: -3.14}
  gains: {speed: 2, heading: 5}
  controller: offset_point
  offset: 0.3
  limits: {speed: 1.5, turn_rate: 3, acceleration: 2}
potential:
  attractive: {shape: hybrid, weight: 1, threshold: 2}
  repulsive: {shape: khatib, weight: 2, influence: 1.5}
  vortex: {weight: 1, influence: 2}
simulation:
  steps: 2000
  escape: {method: random_walk, duration: 0.5, speed: 2, seed: 42, max_escapes: 5}
figure:
  title: limits
  size: [640, 480]
  dpi: 72
  formats: [svg]
  show: [field, potential, obstacles, goal, start, end, path, pose]
  field: {spacing: 0.5, color: uniform}
  path: {color: uniform}
  legend: outside
  parameters: false
  vary:
    key: robot.start.heading
    values: [-3.14, 0, 1.57]
    labels: [west, east, north]
    layout: panels
    columns: 3
