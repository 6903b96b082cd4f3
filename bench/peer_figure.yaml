# The figure ../shared/peers/mpl_figure.py draws, for bench/figure_vs_matplotlib: the lab's
# unicycle with two disc obstacles, a quiver at spacing 0.2 (as the lab and the peer), the
# discs, start, end and goal markers, the path, axis labels, title and legend; 800 x 800 px PNG.
# (apfield puts arrows at cell centres, 50 x 50 for this spacing, where the peer draws 51 x 51.)
title: Unicycle, two disc obstacles
workspace: [0, 10, 0, 10]
goal: [6, 6]
obstacles:
  - {center: [4, 4], radius: 0.2}
  - {center: [6, 4], radius: 0.2}
robot:
  model: unicycle
  start: {position: [2, 1], speed: 1, heading: 0.7853981633974483}
  gains: {speed: 1, heading: 10}
simulation: {dt: 0.01, steps: 299}
figure:
  size: [800, 800]
  show: [field, obstacles, goal, start, end, path]
  field: {spacing: 0.2}
  parameters: false
  formats: [png]
