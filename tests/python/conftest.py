"""Shared fixtures of the Python package's tests: the rotviz program under test (ROTVIZ_PROGRAM,
set by tests/CMakeLists.txt beside PYTHONPATH), run in a folder of the test's own, so that what
the package gives can be held to what the program gives for the same figure."""

import json
import os
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
# The package's folder as absolute paths, so that pytest run in another folder (pytester's
# subprocesses) finds it too.
os.environ["PYTHONPATH"] = os.pathsep.join(
    os.path.abspath(p) for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p)


class Program:
    def __init__(self, path: str, folder: Path) -> None:
        self.path = path
        self.folder = folder

    def run(self, *args: str, check: bool = True) -> subprocess.CompletedProcess:
        done = subprocess.run([self.path, *args], cwd=self.folder, capture_output=True,
                              text=True, timeout=300)
        if check and done.returncode not in (0,):
            raise AssertionError(f"rotviz {' '.join(args)}: exit {done.returncode}: {done.stderr}")
        return done

    def json(self, *args: str) -> dict:
        return json.loads(self.run(*args).stdout)


@pytest.fixture
def program(tmp_path: Path) -> Program:
    path = os.environ.get("ROTVIZ_PROGRAM")
    if not path:
        pytest.fail("ROTVIZ_PROGRAM must name the rotviz program under test")
    return Program(path, tmp_path)


@pytest.fixture
def repo() -> Path:
    return REPO
