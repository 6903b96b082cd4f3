"""apfield.basin against `apfield basin --csv`: the same cells, outcomes and metrics."""
import math

import numpy as np
import pytest

import apfield
from conftest import read_csv

GRID = 12


def basin_csv(cli, scenario_file, tmp_path, *options):
    csv_file = tmp_path / "basin.csv"
    cli("basin", scenario_file, "--grid", GRID, *options, "--csv", csv_file, "--out", tmp_path,
        "--format", "png", "--quiet")
    return read_csv(csv_file)


def cells(basin):
    """(row, column) of each cell in CSV order: row by row from the bottom-left."""
    return [(r, c) for r in range(basin.grid) for c in range(basin.grid)]


@pytest.mark.parametrize("options", [{}, {"heading": 0.5}, {"headings": 3}])
def test_outcomes_and_metrics_equal_the_csv(figures, cli, tmp_path, options):
    scenario_file = figures / "basin_two_discs_unicycle.yaml"
    flags = [x for key, value in options.items() for x in (f"--{key}", value)]
    rows = basin_csv(cli, scenario_file, tmp_path, *flags)
    basin = apfield.basin(apfield.load(str(scenario_file)), GRID, **options)
    assert basin.outcome.shape == (GRID, GRID)
    assert basin.outcome.dtype.kind == "U"
    for (r, c), row in zip(cells(basin), rows, strict=True):
        assert (basin.x[c], basin.y[r]) == (float(row["x"]), float(row["y"]))
        assert basin.outcome[r, c] == row["outcome"]
        assert basin.metrics["steps"][r, c] == float(row["steps"])
        for name, values in basin.metrics.items():
            # The CSV writes 12 significant digits, and nothing where a run has no value.
            value = values[r, c]
            assert (row[name] == "") if math.isnan(value) else (float(row[name]) == float(f"{value:.12g}"))


def test_an_integrator_has_no_turn_effort(figures):
    basin = apfield.basin(apfield.load(str(figures / "basin_two_discs_integrator.yaml")), 4)
    assert np.isnan(basin.metrics["turn_effort"]).all()
    assert not np.isnan(basin.metrics["path_length"]).any()


def test_progress_is_reported_up_to_every_run(figures):
    calls = []
    apfield.basin(apfield.load(str(figures / "basin_two_discs_unicycle.yaml")), 8, headings=2,
                  progress=lambda done, total: calls.append((done, total)))
    assert calls[-1] == (128, 128)
    assert all(done <= total for done, total in calls)


def test_options_the_cli_refuses_are_input_errors(figures):
    unicycle = apfield.load(str(figures / "basin_two_discs_unicycle.yaml"))
    with pytest.raises(apfield.InputError, match="grid: 1 is not in the range 2 to 2000"):
        apfield.basin(unicycle, 1)
    with pytest.raises(apfield.InputError, match="not both"):
        apfield.basin(unicycle, 4, heading=0.1, headings=4)
    integrator = apfield.load(str(figures / "basin_two_discs_integrator.yaml"))
    with pytest.raises(apfield.InputError, match="are for a unicycle"):
        apfield.basin(integrator, 4, heading=0.1)
