# Counting a swept obstacle list's polygon vertices once read a disc's missing `polygon` key from
# yaml-cpp's zombie node, which throws: every sweep of `obstacles` failed as "not valid YAML".
map: {file: maps/room.yaml, unknown: free}
goal: [4.2, 4.2]
obstacles: []
robot: {model: integrator, radius: 0.1, start: {position: [0.8, 0.8]}}
sweep:
  set:
    obstacles: [[{center: [2, 2], radius: 0.1}], [{center: [2, 2], radius: 0.1}, {polygon: [[3.2, 1.2], [3.6, 1.2], [3.6, 1.8]]}]]
