"""apfield.sweep against `apfield sweep --set ... --csv`."""
import numpy as np
import pytest

import apfield
from conftest import read_csv


def test_runs_equal_the_sweep_csv(figures, cli, tmp_path):
    scenario_file = figures / "sweep_q3_4_beta_ratio.yaml"
    csv_file = tmp_path / "sweep.csv"
    cli("sweep", scenario_file, "--set", "potential.repulsive.weight=1,5,20",
        "--set", "obstacles[0].center=[5, 5],[3, 5]", "--csv", csv_file, "--out", tmp_path,
        "--format", "png", "--quiet")
    rows = read_csv(csv_file)
    runs = apfield.sweep(apfield.load(str(scenario_file)),
                         {"potential.repulsive.weight": [1, 5, 20],
                          "obstacles[0].center": [[5, 5], (3, 5)]})
    assert len(runs) == len(rows) == 6
    for run, row in zip(runs, rows, strict=True):
        assert run.outcome == row["outcome"]
        assert float(row["final_distance"]) == float(f"{run.metrics['final_distance']:.12g}")
    assert runs[1].label == "β = 5, centre = [5, 5]"


def test_a_run_is_the_scenario_with_its_value_set(figures):
    scenario = apfield.load(str(figures / "fig07_unicycle_beta20_trajectory.yaml"))
    (run,) = apfield.sweep(scenario, {"potential.repulsive.weight": "20"})
    assert np.array_equal(run.states, apfield.simulate(scenario).states)


def test_the_files_own_sweep_runs_without_set(figures):
    calls = []
    runs = apfield.sweep(apfield.load(str(figures / "sweep_q3_4_beta_ratio.yaml")),
                         progress=lambda done, total: calls.append((done, total)))
    assert len(runs) == 9
    assert calls[-1] == (9, 9)


def test_a_bad_key_is_an_input_error(figures):
    scenario = apfield.load(str(figures / "sweep_q3_4_beta_ratio.yaml"))
    with pytest.raises(apfield.InputError) as raised:
        apfield.sweep(scenario, {"potential.nonsense": [1, 2]})
    assert "--set potential.nonsense=1,2" in str(raised.value)
