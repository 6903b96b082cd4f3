"""apfield.simulate against `apfield simulate --csv` and `--json`, to the bit."""
import json
import math

import numpy as np

import apfield
from conftest import read_csv


def simulated_by_cli(cli, scenario_file, tmp_path):
    csv_file, json_file = tmp_path / "run.csv", tmp_path / "run.json"
    cli("simulate", scenario_file, "--csv", csv_file, "--json", json_file)
    return read_csv(csv_file), json.loads(json_file.read_text())


def test_unicycle_states_equal_the_csv(figures, cli, tmp_path):
    scenario_file = figures / "fig05_unicycle_trajectory.yaml"
    rows, record = simulated_by_cli(cli, scenario_file, tmp_path)
    run = apfield.simulate(apfield.load(str(scenario_file)))
    expected = np.array([[float(row[k]) for k in ("x", "y", "v", "theta")] for row in rows])
    assert run.states.shape == (len(rows), 4)
    assert np.array_equal(run.states, expected)
    assert np.array_equal(run.positions, expected[:, :2])
    assert np.array_equal(run.t, [float(row["t"]) for row in rows])
    assert run.outcome == record["outcome"]
    assert run.outcome_step == record["outcome_step"]


def test_integrator_positions_and_metrics_equal_the_cli(figures, cli, tmp_path):
    scenario_file = figures / "fig03_integrator_trajectory.yaml"
    rows, record = simulated_by_cli(cli, scenario_file, tmp_path)
    run = apfield.simulate(apfield.load(str(scenario_file)))
    assert run.states.shape == (len(rows), 2)
    assert np.array_equal(run.positions, [[float(row["x"]), float(row["y"])] for row in rows])
    for name in ("path_length", "control_effort", "revolutions", "time_near_obstacles"):
        assert run.metrics[name] == record[name], name
    assert run.metrics["steps"] == record["steps"]
    assert math.isnan(run.metrics["turn_effort"])  # an integrator does not turn


def test_metric_names_are_the_csv_columns(figures, cli, tmp_path):
    csv_file = tmp_path / "sweep.csv"
    scenario_file = figures / "fig03_integrator_trajectory.yaml"
    cli("sweep", scenario_file, "--set", "potential.repulsive.weight=1", "--csv", csv_file,
        "--out", tmp_path, "--quiet")
    header = read_csv(csv_file)[0].keys()
    run = apfield.simulate(apfield.load(str(scenario_file)))
    assert list(header) == ["potential.repulsive.weight", "outcome", *run.metrics]


def test_critical_points_are_those_of_the_json(figures, cli, tmp_path):
    scenario_file = figures / "fig07_unicycle_beta20_trajectory.yaml"
    _, record = simulated_by_cli(cli, scenario_file, tmp_path)
    points = apfield.simulate(apfield.load(str(scenario_file))).critical_points
    assert points, "β = 20α moves a minimum off the goal"
    assert [p["kind"] for p in points] == [p["kind"] for p in record["critical_points"]]
    assert [list(p["position"]) for p in points] == [p["position"] for p in record["critical_points"]]
    assert [p["potential"] for p in points] == [p["potential"] for p in record["critical_points"]]


def test_progress_ends_at_the_total(figures):
    calls = []
    apfield.simulate(apfield.load(str(figures / "fig03_integrator_trajectory.yaml")),
                     progress=lambda done, total: calls.append((done, total)))
    assert calls[-1] == (1, 1)
