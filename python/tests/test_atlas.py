# atlas gives the atlas of `msseg atlas`; atlas_metrics scores any per-corner UVs, with exact
# answers on a square whose UVs are built here.
import json

import numpy as np
import pytest

import msseg

# The unit square in the plane z = 0 as two triangles.
SQUARE_V = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=float)
SQUARE_F = np.array([[0, 1, 2], [0, 2, 3]])


def corner_uv(V, F, transform):
    """per corner, the UV `transform` gives the vertex's x and y."""
    return np.array([transform(V[v][:2]) for face in F for v in face], dtype=float)


def test_atlas_metrics_of_an_isometry_are_exact():
    uv = corner_uv(SQUARE_V, SQUARE_F, lambda p: 0.5 * p + 0.25)  # a similarity: no stretch
    m = msseg.atlas_metrics(SQUARE_V, SQUARE_F, uv, [0, 0])
    assert m["charts"] == 1
    assert m["l2_stretch"] == pytest.approx(1.0, abs=1e-12)
    assert m["linf_stretch"] == pytest.approx(1.0, abs=1e-12)
    assert m["angle_distortion_degrees"] == pytest.approx(0.0, abs=1e-9)
    assert m["packing_efficiency"] == pytest.approx(0.25, abs=1e-12)
    assert m["flipped_triangles"] == 0
    assert m["overlapping_triangle_pairs"] == 0
    assert m["seam_length_ratio"] == 0


def test_atlas_metrics_of_a_stretch_and_a_fold():
    # v halved against u: once the UVs have the surface's area, the map from UV to the surface
    # has singular values sqrt(2) and 1 / sqrt(2): L2 = sqrt((2 + 1/2) / 2), L-inf = sqrt(2).
    stretched = corner_uv(SQUARE_V, SQUARE_F, lambda p: [0.4 * p[0], 0.2 * p[1]])
    m = msseg.atlas_metrics(SQUARE_V, SQUARE_F, stretched, [0, 0])
    assert m["l2_stretch"] == pytest.approx(np.sqrt(1.25), rel=1e-12)
    assert m["linf_stretch"] == pytest.approx(np.sqrt(2), rel=1e-12)
    # The second triangle mirrored across the diagonal: it flips, and covers the first.
    folded = corner_uv(SQUARE_V, SQUARE_F, lambda p: 0.5 * p)
    folded[5] = [0.5, 0.0]
    m = msseg.atlas_metrics(SQUARE_V, SQUARE_F, folded, [0, 0])
    assert m["flipped_triangles"] == 1
    assert m["overlapping_triangle_pairs"] == 1
    assert m["overlapping_charts"] == 1


def test_atlas_metrics_rejects_a_bad_uv_shape():
    with pytest.raises(ValueError, match="uv must have shape"):
        msseg.atlas_metrics(SQUARE_V, SQUARE_F, np.zeros((4, 2)), [0, 0])


def test_atlas_gives_the_tools_atlas(tool, fandisk, fandisk_path, tmp_path):
    V, F, _ = fandisk
    stats_path = tmp_path / "stats.json"
    tool("atlas", fandisk_path, "-o", tmp_path / "out.obj", "--charts", 12, "--stats",
         stats_path, "--quiet")
    expected = json.loads(stats_path.read_text())
    stats = {}
    uv, uv_index, charts = msseg.atlas(V, F, 12, statistics=stats)
    assert uv.shape == (3 * len(F), 2) and uv_index.shape == F.shape
    assert charts.shape == (len(F),)
    assert stats["charts"] == expected["charts"] == len(np.unique(charts))
    for key in ("l2_stretch", "linf_stretch", "packing_efficiency", "seam_length_ratio"):
        assert stats[key] == pytest.approx(expected["metrics"][key], rel=1e-12), key
    assert stats["flipped_triangles"] == 0 and stats["overlapping_charts"] == 0
    assert np.all((uv >= 0) & (uv <= 1))
    # Corners with one vt number share their UV; the metrics of the returned atlas are its own.
    flat = uv_index.reshape(-1)
    first = np.full(flat.max() + 1, -1)
    first[flat[::-1]] = np.arange(len(flat))[::-1]
    np.testing.assert_array_equal(uv, uv[first[flat]])
    again = msseg.atlas_metrics(V, F, uv, charts)
    assert again["l2_stretch"] == pytest.approx(stats["l2_stretch"], rel=1e-12)
    assert again["packing_efficiency"] == pytest.approx(stats["packing_efficiency"], rel=1e-12)
