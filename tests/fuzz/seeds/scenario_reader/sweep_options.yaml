--set obstacles[0].center=[3,3]:[7,7]:3,[5,5]
--set simulation.dt=0.01,0.02
--metric revolutions
# The fuzzer takes the lines above as the command line's --set and --metric.
workspace: [0, 10, 0, 10]
goal: [6, 6]
obstacles: [{center: [4, 4], radius: 0.2}]
robot: {model: integrator, start: {position: [2, 1]}}
sweep:
  set: {potential.repulsive.weight: "0.5:2:4"}
  metric: least_clearance
