# Shared fixtures: the fandisk mesh, the command-line tool, and small meshes built for a test.
# ctest passes MSSEG_CGAL_DATA_DIR and MSSEG_TOOL; run by hand, the defaults are build/'s.
import os
import pathlib
import subprocess

import numpy as np
import pytest

import msseg

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def data_dir():
    path = pathlib.Path(os.environ.get("MSSEG_CGAL_DATA_DIR", ROOT / "build/cgal-data/data"))
    if not (path / "meshes/fandisk.off").exists():
        pytest.skip(f"CGAL's data folder is not at {path} (set MSSEG_CGAL_DATA_DIR)")
    return path


@pytest.fixture(scope="session")
def fandisk_path(data_dir):
    return str(data_dir / "meshes/fandisk.off")


@pytest.fixture(scope="session")
def fandisk(fandisk_path):
    return msseg.read_mesh(fandisk_path)


@pytest.fixture(scope="session")
def tool():
    path = pathlib.Path(os.environ.get("MSSEG_TOOL", ROOT / "build/msseg"))
    if not path.exists():
        pytest.skip(f"the msseg tool is not at {path} (set MSSEG_TOOL)")

    def run(*args, check=True):
        result = subprocess.run([str(path), *map(str, args)], capture_output=True, text=True)
        if check and result.returncode != 0:
            raise AssertionError(f"msseg {' '.join(map(str, args))}: {result.stderr}")
        return result

    return run


def cube():
    """The unit cube: 8 vertices, 12 outward-facing triangles, 2 per side."""
    V = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], dtype=float)
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    F = np.array([t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))], dtype=np.int64)
    return V, F


def grid(n=6):
    """A flat n x n grid of unit squares in the plane z = 0, two triangles each."""
    V = np.array([[i, j, 0] for j in range(n + 1) for i in range(n + 1)], dtype=float)
    F = []
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i
            F += [(a, a + 1, a + n + 2), (a, a + n + 2, a + n + 1)]
    return V, np.array(F, dtype=np.int64)
