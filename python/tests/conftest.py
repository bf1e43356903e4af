"""Shared fixtures: the source tree and the `huygens` executable (set by CTest, python/CMakeLists.txt)."""
import csv
import os
import pathlib

import numpy as np
import pytest

ROOT = pathlib.Path(os.environ.get("HUYGENS_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


@pytest.fixture(scope="session")
def source_dir():
    return ROOT


@pytest.fixture(scope="session")
def default_scenario():
    return ROOT / "examples" / "default.yaml"


@pytest.fixture(scope="session")
def huygens_exe():
    exe = pathlib.Path(os.environ.get("HUYGENS_EXE", ROOT / "build" / "huygens"))
    if not exe.is_file():
        pytest.fail(f"the huygens executable {exe} is not built (set HUYGENS_EXE)")
    return exe


@pytest.fixture(scope="session")
def read_csv():
    """A CLI's CSV file as (header, {column: float64 array}), each cell read by float() (bit for bit)."""

    def read(path):
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
        return rows[0], {name: np.array([float(r[i]) for r in rows[1:]]) for i, name in enumerate(rows[0])}

    return read
