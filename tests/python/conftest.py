"""Fixtures of the Python module's tests: the command line they are checked against and the
scenario files. CTest sets APFIELD_EXECUTABLE and APFIELD_FIGURES_DIR (tests/CMakeLists.txt)."""
import csv
import io
import os
import pathlib
import subprocess

import pytest


@pytest.fixture(scope="session")
def figures():
    return pathlib.Path(os.environ["APFIELD_FIGURES_DIR"])


@pytest.fixture(scope="session")
def cli():
    """Runs `apfield ARGS...`; returns the finished process (checked with check=False)."""
    executable = os.environ["APFIELD_EXECUTABLE"]

    def run(*args, check=True):
        return subprocess.run([executable, *map(str, args)], capture_output=True, text=True,
                              check=check)

    return run


def read_csv(path):
    """The rows of a CSV file as dicts of strings."""
    return list(csv.DictReader(io.StringIO(pathlib.Path(path).read_text())))
