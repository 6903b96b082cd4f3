"""Sweeps the repulsive weight β with apfield.sweep and plots how far from the goal each run ends,
with the trajectories of a few of the runs beside it.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/sweep_beta.py \
        figures/fig07_unicycle_beta20_trajectory.yaml sweep_beta.png
"""
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import apfield  # noqa: E402

KEY = "potential.repulsive.weight"


def main(scenario_file, png_file):
    scenario = apfield.load(scenario_file)
    betas = np.round(np.geomspace(0.5, 20, 25), 3)
    runs = apfield.sweep(scenario, {KEY: list(betas)})
    final_distance = np.array([run.metrics["final_distance"] for run in runs])
    reached = np.array([run.outcome == "reached" for run in runs])

    figure, (paths, metric) = plt.subplots(1, 2, figsize=(10, 4.4), dpi=110,
                                           layout="constrained")
    shown = np.linspace(0, len(runs) - 1, 6).astype(int)
    colours = plt.cm.viridis(np.linspace(0, 0.9, len(shown)))
    for index, colour in zip(shown, colours):
        paths.plot(*runs[index].positions.T, color=colour, linewidth=1.2,
                   label=f"β = {betas[index]:g}")
    for obstacle in scenario.obstacles:
        paths.add_patch(plt.Circle(obstacle["center"], max(obstacle["radius"], 0.06), color="k"))
    paths.plot(*scenario.goal, marker="*", markersize=14, color="#009E73",
               markeredgecolor="black", linestyle="none", label="goal")
    # The region the runs cover, with a margin: the workspace is mostly empty.
    reach = np.concatenate([runs[index].positions for index in shown])
    low, high = reach.min(axis=0) - 0.5, reach.max(axis=0) + 0.5
    paths.set(xlabel="x [m]", ylabel="y [m]", aspect="equal", xlim=(low[0], high[0]),
              ylim=(low[1], high[1]), title="(a)  trajectories")
    paths.legend(fontsize=8, loc="lower right")

    metric.plot(betas, final_distance, color="#0072B2", marker="o", markersize=4)
    metric.scatter(betas[reached], final_distance[reached], color="#009E73", zorder=3,
                   label="reached")
    metric.axhline(0.1, color="gray", linestyle="--", linewidth=1, label="goal tolerance")
    metric.set(xscale="log", xlabel="β (repulsive weight)", ylabel="final distance to the goal [m]",
               title="(b)  final distance to the goal against β")
    metric.legend(fontsize=8)
    figure.suptitle(f"The unicycle of {pathlib.Path(scenario_file).name}, β swept from "
                    f"{betas[0]:g} to {betas[-1]:g} ({len(runs)} runs)", fontsize=10)
    pathlib.Path(png_file).parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(png_file)
    print(f"{png_file}: {len(runs)} runs, {reached.sum()} reached")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
