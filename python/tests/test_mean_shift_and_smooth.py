# mean_shift_face_normals and smooth_mesh on shapes whose answer is known, and smooth_mesh
# against `msseg smooth`.
import numpy as np
import pytest

import msseg
from conftest import cube, grid


def raw_normals(V, F):
    n = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    return n / np.linalg.norm(n, axis=1, keepdims=True)


def test_cube_normals_stay_exact():
    # Within h_n = 0.3 of an axis there are only the samples of the same side, which share
    # that normal exactly; the literal mean keeps it, and without pruning each side is a mode.
    V, F = cube()
    stats = {}
    normals, modes = msseg.mean_shift_face_normals(V, F, literal=True, statistics=stats)
    assert normals.shape == (12, 3) and normals.dtype == np.float64
    np.testing.assert_allclose(normals, raw_normals(V, F), atol=1e-12)
    assert stats["modes"] == 6
    # One mode per side: faces share a mode exactly when they share a normal.
    assert modes.dtype == np.int32 and sorted(set(modes.tolist())) == list(range(6))
    same_normal = np.all(np.isclose(normals[:, None, :], normals[None, :, :]), axis=2)
    assert np.array_equal(same_normal, modes[:, None] == modes[None, :])


def test_normals_of_a_noisy_plane_are_flattened():
    # A flat grid with one raised vertex: the faces round it are within h_n of the plane's
    # normal, so their filtered normals return to (0, 0, 1).
    V, F = grid(8)
    V[40, 2] = 0.05
    normals, modes = msseg.mean_shift_face_normals(V, F, normal_bandwidth=0.5)
    assert set(modes.tolist()) == {0}
    np.testing.assert_allclose(normals, np.tile([0, 0, 1], (len(F), 1)), atol=1e-3)


def test_a_plane_does_not_move():
    # Every filtered normal is (0, 0, 1) and every displacement in the plane is orthogonal
    # to it, so the fitting has nothing to do.
    V, F = grid(6)
    np.testing.assert_allclose(msseg.smooth_mesh(V, F), V, atol=1e-12)


def test_smoothed_rows_follow_V():
    # A duplicate of vertex 3 moves with it; a vertex no face uses stays put.
    V, F = grid(6)
    V[24, 2] = 0.2
    extra = np.vstack([V, V[24], [5.0, 5.0, 5.0]])
    smoothed = msseg.smooth_mesh(extra, F)
    reference = msseg.smooth_mesh(V, F)
    assert smoothed.shape == extra.shape
    np.testing.assert_array_equal(smoothed[:len(V)], reference)
    np.testing.assert_array_equal(smoothed[len(V)], reference[24])
    np.testing.assert_array_equal(smoothed[-1], [5.0, 5.0, 5.0])
    assert abs(reference[24, 2]) < 0.2  # the bump was flattened


def read_off_vertices(path):
    lines = [line.split() for line in open(path) if line.strip() and not line.startswith("#")]
    return np.array(lines[2:2 + int(lines[1][0])], dtype=float)


def test_smooth_gives_the_tools_positions(tool, fandisk, fandisk_path, tmp_path):
    V, F, _ = fandisk
    out = tmp_path / "smooth.off"
    tool("smooth", fandisk_path, "-o", out, "--hn", 0.4, "--iterations", 5, "--quiet")
    smoothed = msseg.smooth_mesh(V, F, normal_bandwidth=0.4, number_of_fitting_iterations=5)
    np.testing.assert_array_equal(smoothed, read_off_vertices(out))
