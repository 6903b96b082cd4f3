"""Ctrl-C stops a long call with KeyboardInterrupt, and exceptions of a progress callback stop it
too. The interrupted map would take minutes; the test only waits for the process to end."""
import os
import subprocess
import sys
import textwrap

import pytest

import apfield

# SIGINT is sent by a timer started from the first progress report, so that it arrives while the
# map is being computed (neither before the call nor after it).
INTERRUPTED = textwrap.dedent("""
    import os, signal, sys, threading
    import apfield
    scenario = apfield.load(sys.argv[1])
    reports = []
    def progress(done, total):
        if not reports:
            threading.Timer(0.2, os.kill, (os.getpid(), signal.SIGINT)).start()
        reports.append((done, total))
    try:
        apfield.basin(scenario, 1000, headings=16, progress=progress)
    except KeyboardInterrupt:
        done, total = reports[-1]
        print(f"interrupted at {done} of {total}")
""")


def test_ctrl_c_raises_keyboard_interrupt(figures):
    finished = subprocess.run(
        [sys.executable, "-c", INTERRUPTED, str(figures / "basin_two_discs_unicycle.yaml")],
        capture_output=True, text=True, timeout=120, env=os.environ)
    assert finished.returncode == 0, finished.stderr
    words = finished.stdout.split()
    assert words[:2] == ["interrupted", "at"]
    assert int(words[2]) < int(words[4]) == 1000 * 1000 * 16, "the map was stopped early"


def test_an_exception_of_the_progress_callback_stops_the_call(figures):
    def progress(done, total):
        raise ZeroDivisionError("stop here")

    with pytest.raises(ZeroDivisionError, match="stop here"):
        apfield.basin(apfield.load(str(figures / "basin_two_discs_unicycle.yaml")), 200,
                      progress=progress)
