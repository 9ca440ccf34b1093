# Bad input raises ValueError with a one-line message (the library's or the tool's), never a
# crash: wrong shapes and dtypes, indices out of range, NaN, an empty mesh, bad keywords.
import numpy as np
import pytest

import msseg
from conftest import cube

FUNCTIONS = [
    lambda V, F: msseg.segment_mesh(V, F, 2),
    lambda V, F: msseg.mean_shift_face_normals(V, F),
    lambda V, F: msseg.smooth_mesh(V, F),
    lambda V, F: msseg.evaluate(V, F, np.zeros(len(F), int), [np.zeros(len(F), int)]),
]


def raises_everywhere(V, F, message):
    for function in FUNCTIONS:
        with pytest.raises(ValueError) as error:
            function(V, F)
        assert str(error.value) == message
        assert "\n" not in str(error.value)


V, F = cube()


@pytest.mark.parametrize("bad_V, message", [
    (V[:, :2], "V must have shape (n, 3), got (8, 2)"),
    (V.ravel(), "V must have shape (n, 3), got (24,)"),
    (V[None], "V must have shape (n, 3), got (1, 8, 3)"),
    (V.astype(complex), "V must hold real numbers (e.g. float64), not complex128"),
    (V > 0, "V must hold real numbers (e.g. float64), not bool"),
    (V.astype(str), "V must hold real numbers (e.g. float64), not <U32"),
    (None, "V must hold real numbers (e.g. float64), not object"),
])
def test_wrong_vertex_arrays(bad_V, message):
    raises_everywhere(bad_V, F, message)


@pytest.mark.parametrize("bad_F, message", [
    (F[:, :2], "F must have shape (m, 3), got (12, 2)"),
    (np.hstack([F, F[:, :1]]), "F must have shape (m, 3), got (12, 4)"),
    (F.astype(float), "F must hold integer vertex indices (e.g. int32 or int64), not float64"),
])
def test_wrong_face_arrays(bad_F, message):
    raises_everywhere(V, bad_F, message)


def test_index_out_of_range():
    bad = F.copy()
    bad[3, 1] = 8
    raises_everywhere(V, bad, "face 3 has vertex index 8, out of range (8 vertices)")
    bad[3, 1] = -1
    raises_everywhere(V, bad, "face 3 has vertex index -1, out of range (8 vertices)")


def test_nan_and_infinite_coordinates():
    bad = V.copy()
    bad[5, 2] = np.nan
    raises_everywhere(bad, F, "vertex 5 has a NaN coordinate")
    bad[5, 2] = np.inf
    raises_everywhere(bad, F, "vertex 5 has an infinite coordinate")
    raises_everywhere(bad.astype(np.float32), F, "vertex 5 has an infinite coordinate")


def test_empty_meshes():
    raises_everywhere(np.zeros((0, 3)), np.zeros((0, 3), int), "no vertices")
    raises_everywhere(V, np.zeros((0, 3), int), "no faces")
    raises_everywhere(V, np.array([[0, 0, 1], [2, 2, 2]]),
                      "every face is degenerate (2 faces with fewer than 3 distinct vertices)")


@pytest.mark.parametrize("keywords, message", [
    ({"charts": 0}, "charts must be at least 1, got 0"),
    ({"threads": -1}, "threads must be at least 0, got -1"),
    ({"threads": 5000}, "threads must be at most 4096, got 5000"),
    ({"random_seed": -3}, "random_seed must be at least 0, got -3"),
    ({"chart_cost": "fast"},
     "chart_cost must be 'crease-concavity', 'feature', 'crease', 'mcgim' or 'auto', not 'fast'"),
    ({"geometric_bandwidth": -0.5},
     "geometric bandwidth h_g must be a positive finite number, got -0.5"),
    ({"geometric_bandwidth": -1e-9},
     "geometric bandwidth h_g must be a positive finite number, got -1e-09"),
    ({"normal_bandwidth": float("nan")},
     "normal bandwidth h_n must be a positive finite number, got nan"),
])
def test_bad_keywords(keywords, message):
    with pytest.raises(ValueError) as error:
        msseg.segment_mesh(V, F, **keywords)
    assert str(error.value) == message


def test_bad_labels():
    good = np.zeros(len(F), int)
    cases = [
        (good[:5], [good], "labels must have shape (12,), one label per face of F, got (5,)"),
        (good - 1, [good], "labels[0] is the negative label -1"),
        (good.astype(float), [good], "labels must hold integer labels, not float64"),
        (good, [], "references is empty: give at least one reference segmentation"),
        (good, [good, good[:3]],
         "references[1] must have shape (12,), one label per face of F, got (3,)"),
        (good, 7, "references must be an array of labels or a sequence of them"),
    ]
    for labels, references, message in cases:
        with pytest.raises(ValueError) as error:
            msseg.evaluate(V, F, labels, references)
        assert str(error.value) == message


def test_read_mesh_messages_are_the_tools(tool, tmp_path):
    files = {
        "missing.off": None,
        "nan.off": "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n",
        "range.off": "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n",
        "empty.off": "",
        "mesh.xyz": "0 0 0\n",
    }
    for name, text in files.items():
        path = tmp_path / name
        if text is not None:
            path.write_text(text)
        with pytest.raises(ValueError) as error:
            msseg.read_mesh(str(path))
        result = tool("segment", path, "-o", tmp_path / "out.ply", "--quiet", check=False)
        assert result.returncode == 2
        assert result.stderr.strip() == "msseg segment: error: " + str(error.value)


def test_unsigned_indices_and_labels_keep_their_value():
    # Read as int64, the uint64 index 2^63 + 5 was reported as a negative index, and the
    # uint64 label 2^64 - 1 as "negative label -1".
    bad = F.astype(np.uint64)
    bad[3, 1] = 2**63 + 5
    raises_everywhere(V, bad, "face 3 has vertex index 9223372036854775813, out of range "
                              "(8 vertices)")
    labels = np.zeros(len(F), np.uint64)
    labels[4] = 2**64 - 1
    result = msseg.evaluate(V, F, labels, [labels])
    assert result["segments"] == 2
    assert result["mean"]["hamming_distance"] == 0


def test_a_nul_in_a_path_is_named():
    with pytest.raises(ValueError) as error:
        msseg.read_mesh("mesh\0hidden.off")
    assert str(error.value) == ("path 'mesh\\0hidden.off' contains a NUL character, which no file "
                                "name can hold")
