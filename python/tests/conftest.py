"""Shared fixtures: the repository, the command-line binary, short copies of shipped scenarios."""
import json
import os
import pathlib
import re
import subprocess

import pytest

ROOT = pathlib.Path(os.environ.get("FDYN_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
FDYN = pathlib.Path(os.environ.get("FDYN_BINARY", ROOT / "build" / "fdyn"))
DATA = ROOT / "data"
SPHERE = DATA / "scenarios" / "sphere_drop.yaml"
CASE5 = DATA / "scenarios" / "tiltrotor_case5_hover_climb.yaml"
TILTROTOR = DATA / "vehicles" / "tiltrotor_paper000.yaml"


def short_copy(src: pathlib.Path, folder: pathlib.Path, duration: str) -> pathlib.Path:
    """A copy of a shipped scenario with another duration, its relative paths made absolute
    (what fdyn.run(src, overrides={"duration": ...}) runs)."""
    text = src.read_text()
    text = re.sub(r"^duration:.*$", f"duration: {duration}", text, count=1, flags=re.M)
    text = text.replace("../", str(src.parent.parent) + "/")
    text = re.sub(r"^name:.*$", f"name: {src.stem}", text, count=1, flags=re.M)
    # Metric windows past the new end are refused: a cut-short copy drops its metrics.
    text = re.sub(r"^metrics:.*?(?=^\S|\Z)", "", text, count=1, flags=re.M | re.S)
    dst = folder / src.name
    dst.write_text(text)
    return dst


def cli(*args, check=True):
    """Runs build/fdyn; returns the CompletedProcess (stderr text)."""
    p = subprocess.run([str(FDYN), *map(str, args)], capture_output=True, text=True)
    if check and p.returncode not in (0, 5):
        raise AssertionError(f"fdyn {' '.join(map(str, args))} exited {p.returncode}: {p.stderr}")
    return p


def cli_error(*args):
    """The message of a failing command-line run (its stderr without the 'fdyn: error: ' prefix)."""
    p = cli(*args, check=False)
    assert p.returncode in (2, 3), p.stderr
    line = p.stderr.strip()
    for prefix in ("fdyn: error: ", "fdyn: numerical failure: "):
        if line.startswith(prefix):
            return line[len(prefix):]
    return line


def read_json(p):
    return json.loads(pathlib.Path(p).read_text())


# Summary fields that differ between any two runs (timing).
VOLATILE = {"wall_time_s", "real_time_factor"}


def stable(summary: dict) -> dict:
    return {k: v for k, v in summary.items() if k not in VOLATILE}


@pytest.fixture(scope="session")
def fdyn_module():
    import fdyn
    return fdyn
