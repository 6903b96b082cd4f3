# 3,000 sweep runs. Each run's copy of the document took the swept value's node itself, which
# joined the copy to every copy before it: reading took 100 s and 6.8 GB in a release build.
workspace: [0, 10, 0, 10]
goal: [6, 6]
obstacles: [{center: [4, 4], radius: 0.2}]
robot: {model: integrator, start: {position: [2, 1]}}
sweep:
  set:
    potential.repulsive.weight: "1:2:1000"
    potential.attractive.weight: [1, 2, 3]
