"""apfield.load: files and YAML text, and InputError as the command line words it."""
import pathlib

import pytest

import apfield

SCENARIO = """
workspace: [0, 10, 0, 10]
goal: [6, 6]
obstacles: [{center: [4, 4], radius: 0}]
robot: {model: integrator, start: {position: [2, 1]}}
simulation: {dt: 0.01, steps: 50}
"""


def test_a_path_loads_the_file(figures):
    scenario = apfield.load(str(figures / "fig05_unicycle_trajectory.yaml"))
    assert scenario.file == str(figures / "fig05_unicycle_trajectory.yaml")
    assert scenario.robot == "unicycle"
    assert scenario.study == "run"
    assert scenario.title == "Unicycle, point obstacle at (4, 4)"
    assert "unicycle, 1 obstacles, run" in repr(scenario)


def test_a_pathlib_path_loads_the_file(figures):
    assert apfield.load(figures / "sweep_q3_4_beta_ratio.yaml").study == "sweep"


def test_text_that_is_no_file_is_yaml():
    scenario = apfield.load(SCENARIO)
    assert scenario.file == "<string>"
    assert scenario.robot == "integrator"
    assert scenario.yaml == SCENARIO


def test_a_bad_file_raises_what_the_command_line_prints(tmp_path, cli):
    bad = tmp_path / "bad.yaml"
    bad.write_text(SCENARIO.replace("dt: 0.01", "dt: -1"))
    with pytest.raises(apfield.InputError) as raised:
        apfield.load(str(bad))
    error = raised.value
    printed = cli("simulate", bad, check=False)
    assert printed.returncode == 2
    assert printed.stderr == "apfield: " + str(error) + "\n"
    assert error.file == str(bad)
    assert error.line == 6
    assert error.column > 0
    assert str(error) == f"{bad}:{error.line}:{error.column}: {error.message}"
    assert isinstance(error, ValueError)


def test_bad_yaml_text_names_the_string():
    with pytest.raises(apfield.InputError) as raised:
        apfield.load(SCENARIO + "robot: [unclosed\n")
    error = raised.value
    assert error.file == "<string>"
    assert error.line > 0
    assert "not valid YAML" in error.message
    assert str(error).startswith("<string>:")


def test_a_mistyped_path_is_no_such_file(tmp_path):
    missing = tmp_path / "missing.yaml"
    with pytest.raises(apfield.InputError) as raised:
        apfield.load(str(missing))
    assert raised.value.file == str(missing)
    assert raised.value.line == 0
    assert "no such file" in raised.value.message


def test_input_error_is_an_exception_class():
    assert issubclass(apfield.InputError, Exception)
    assert apfield.InputError.file is None
    assert pathlib.Path(apfield.__file__).name.startswith("apfield")


ON_A_MAP = """
map: {file: maps/room.yaml}
goal: [0.5, 0.5]
obstacles: [{center: [3.5, 3.5], radius: 0.2}, {polygon: [[3, 0], [3.8, 0.2], [3.2, 1]]}]
robot: {model: integrator, start: {position: [0.5, 3.5]}}
"""


def write_room(folder):
    """A 4 x 4 m map of 1 m cells, its one occupied cell at (1..2, 2..3), beside a scenario."""
    maps = folder / "maps"
    maps.mkdir(parents=True)
    (maps / "room.yaml").write_text("image: room.pgm\nresolution: 1\norigin: [0, 0, 0]\n"
                                    "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    (maps / "room.pgm").write_text("P2\n4 4\n255\n255 255 255 255\n255 0 255 255\n"
                                   "255 255 255 255\n255 255 255 255\n")
    (folder / "scene.yaml").write_text(ON_A_MAP)
    return folder / "scene.yaml"


def test_a_scenario_on_a_map_reads_its_map_beside_the_file(tmp_path, monkeypatch):
    scene = write_room(tmp_path / "scenes")
    monkeypatch.chdir(tmp_path)
    scenario = apfield.load(scene)
    assert scenario.workspace == (0, 4, 0, 4)
    assert scenario.obstacles == [{"center": (3.5, 3.5), "radius": 0.2},
                                  {"polygon": [(3, 0), (3.8, 0.2), (3.2, 1)]}]
    assert "integrator, 2 obstacles and a map, run" in repr(scenario)
    # A sweep re-reads the file's text: its map still leads from the file's folder.
    runs = apfield.sweep(scenario, set={"robot.start.position": [[0.5, 3.5], [3.5, 2.5]]})
    assert len(runs) == 2


def test_text_leads_its_map_path_from_the_current_directory(tmp_path, monkeypatch):
    write_room(tmp_path)
    monkeypatch.chdir(tmp_path)
    assert apfield.load(ON_A_MAP).workspace == (0, 4, 0, 4)
    monkeypatch.chdir(tmp_path / "maps")
    with pytest.raises(apfield.InputError) as raised:
        apfield.load(ON_A_MAP)
    assert str(raised.value) == ("<string>:2:13: map.file: cannot use the map: maps/room.yaml: "
                                 "no such file")
