"""apfield.render and apfield.compare against `apfield render` and `apfield compare --json`."""
import json

import pytest

import apfield


def test_render_writes_what_the_cli_writes(figures, cli, tmp_path):
    scenario_file = figures / "fig03_integrator_trajectory.yaml"
    out_dir = tmp_path / "made" / "here"
    written = apfield.render(apfield.load(str(scenario_file)), str(out_dir), ("png", "svg"))
    assert written == [str(out_dir / "fig03_integrator_trajectory.png"),
                       str(out_dir / "fig03_integrator_trajectory.svg")]
    cli("render", scenario_file, "--out", tmp_path / "cli", "--format", "png,svg")
    for file in written:
        name = file.rsplit("/", 1)[1]
        assert open(file, "rb").read() == (tmp_path / "cli" / name).read_bytes()


def test_a_scenario_from_text_renders_as_scenario(figures, tmp_path):
    text = (figures / "fig03_integrator_trajectory.yaml").read_text()
    assert apfield.render(apfield.load(text), tmp_path) == [str(tmp_path / "scenario.png")]


def test_an_unknown_format_is_an_input_error(figures, tmp_path):
    with pytest.raises(apfield.InputError, match="'gif' is not one of png, svg, pdf"):
        apfield.render(apfield.load(str(figures / "fig03_integrator_trajectory.yaml")), tmp_path,
                       ["gif"])


@pytest.fixture(scope="module")
def two_figures(tmp_path_factory, figures):
    out_dir = tmp_path_factory.mktemp("figures")
    first = apfield.render(apfield.load(str(figures / "fig03_integrator_trajectory.yaml")), out_dir)
    second = apfield.render(apfield.load(str(figures / "fig02_integrator_field_final.yaml")), out_dir)
    return first[0], second[0]


@pytest.mark.parametrize("tolerance, threshold", [(0.0, 0.1), (100.0, 0.5)])
def test_compare_is_compare_json(two_figures, cli, tolerance, threshold):
    expected, actual = two_figures
    printed = cli("compare", expected, actual, "--json", "--tolerance", tolerance,
                  "--threshold", threshold, check=False)
    assert apfield.compare(expected, actual, tolerance, threshold) == json.loads(printed.stdout)


def test_compare_of_the_same_image_passes(two_figures):
    result = apfield.compare(two_figures[0], two_figures[0])
    assert (result["verdict"], result["rms"], result["diff_pixels"]) == ("pass", 0, 0)


def test_an_unreadable_image_is_an_input_error(two_figures, tmp_path):
    missing = tmp_path / "missing.png"
    with pytest.raises(apfield.InputError) as raised:
        apfield.compare(two_figures[0], missing)
    assert str(raised.value) == f"{missing}: no such file"
