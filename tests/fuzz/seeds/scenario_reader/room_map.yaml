# A map (tests/fuzz/maps, relative to the fuzzer's working directory, tests/fuzz), a polygon and a
# robot with a size: the workspace is the map's extent.
title: a room on a map
map: {file: maps/room.yaml, unknown: free}
goal: [4.2, 4.2]
obstacles:
  - {center: [1.5, 3.5], radius: 0.2}
  - {polygon: [[3.2, 1.2], [3.6, 1.2], [3.6, 1.8], [3.2, 1.8]]}
  - {polygon: [[1, 1.5], [1.2, 2], [1.5, 1.5]]}
robot:
  model: unicycle
  radius: 0.105
  start: {position: [0.8, 0.8], speed: 0, heading: 0.5}
potential:
  repulsive: {shape: khatib, weight: 1, influence: 0.5}
  vortex: {weight: 0.5, influence: 0.4}
simulation: {dt: 0.02, steps: 100}
