"""Draws a basin map with matplotlib from apfield.basin: which start points reach the goal.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/basin_map.py \
        figures/basin_two_discs_unicycle.yaml basin_map.png [GRID]
"""
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402
from matplotlib.patches import Circle, Patch  # noqa: E402

import apfield  # noqa: E402

# Okabe-Ito colours, as apfield's own basin maps use them: readable by colour-blind readers.
OUTCOME_COLOURS = {
    "reached": "#009E73",
    "stalled": "#0072B2",
    "oscillating": "#E69F00",
    "max_steps": "#BBBBBB",
    "collided": "#D55E00",
    "diverged": "#000000",
}


def main(scenario_file, png_file, grid=120):
    scenario = apfield.load(scenario_file)
    basin = apfield.basin(scenario, grid)
    names = list(OUTCOME_COLOURS)
    codes = np.vectorize(names.index)(basin.outcome)
    x_min, x_max, y_min, y_max = scenario.workspace

    figure, axes = plt.subplots(figsize=(6.4, 5.2), dpi=120)
    axes.imshow(codes, origin="lower", extent=(x_min, x_max, y_min, y_max),
                cmap=ListedColormap(list(OUTCOME_COLOURS.values())), vmin=-0.5,
                vmax=len(names) - 0.5, interpolation="nearest")
    for obstacle in scenario.obstacles:
        axes.add_patch(Circle(obstacle["center"], max(obstacle["radius"], 0.05), color="black"))
    axes.plot(*scenario.goal, marker="*", markersize=16, color="white", markeredgecolor="black")
    shares = {name: np.count_nonzero(basin.outcome == name) / basin.outcome.size for name in names}
    axes.legend(handles=[Patch(color=OUTCOME_COLOURS[name], label=f"{name} · {share:.1%}")
                         for name, share in shares.items() if share > 0],
                loc="upper left", bbox_to_anchor=(1.02, 1), borderaxespad=0, frameon=False)
    axes.set(xlabel="x [m]", ylabel="y [m]", aspect="equal",
             title=f"{scenario.title}\n{grid} × {grid} starts", xlim=(x_min, x_max),
             ylim=(y_min, y_max))
    axes.title.set_fontsize(9)
    pathlib.Path(png_file).parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(png_file, bbox_inches="tight")
    print(f"{png_file}: {', '.join(f'{n} {s:.1%}' for n, s in shares.items() if s > 0)}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], *map(int, sys.argv[3:4]))
