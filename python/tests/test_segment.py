# segment_mesh gives the labels of `msseg segment`, bit for bit, whatever the array layout.
import json
import threading
import time

import numpy as np
import pytest

import msseg


def tool_labels(tool, mesh_path, tmp_path, *options):
    seg = tmp_path / "labels.seg"
    stats = tmp_path / "stats.json"
    tool("segment", mesh_path, "-o", tmp_path / "out.ply", "--labels", seg, "--stats", stats,
         "--quiet", *options)
    return np.loadtxt(seg, dtype=np.int64), json.loads(stats.read_text())


def file_order(labels, report):
    """labels of the mesh's faces, in the file's face order (as --labels writes them)."""
    return labels[report["input_face_to_face"]]


def test_default_parameters_give_the_tools_labels(tool, fandisk, fandisk_path, tmp_path):
    V, F, report = fandisk
    expected, stats = tool_labels(tool, fandisk_path, tmp_path, "--charts", 20)
    py_stats = {"left over": 1}  # emptied, then filled
    labels = msseg.segment_mesh(V, F, 20, statistics=py_stats)
    assert labels.dtype == np.int32 and labels.shape == (len(F),)
    np.testing.assert_array_equal(file_order(labels, report), expected)
    assert "left over" not in py_stats
    for key in ("charts", "modes", "iterations", "stop_reason", "removed_seeds",
                "removed_noise_charts", "pruned_faces", "faces", "input_faces"):
        assert py_stats[key] == stats[key], key
    assert py_stats["hn"] == pytest.approx(stats["parameters"]["hn"], rel=1e-9)


def test_explicit_parameters_give_the_tools_labels(tool, fandisk, fandisk_path, tmp_path):
    V, F, report = fandisk
    expected, _ = tool_labels(tool, fandisk_path, tmp_path, "--charts", 12, "--hg", 0.05,
                              "--hn", 0.4, "--distance", "crease", "--seed", 7, "--threads", 1)
    labels = msseg.segment_mesh(V, F, 12, geometric_bandwidth=0.05, normal_bandwidth=0.4,
                                chart_cost="crease", random_seed=7, threads=1)
    np.testing.assert_array_equal(file_order(labels, report), expected)


def test_no_mean_shift_and_literal_give_the_tools_labels(tool, fandisk, fandisk_path, tmp_path):
    V, F, report = fandisk
    expected, _ = tool_labels(tool, fandisk_path, tmp_path, "--charts", 8, "--no-mean-shift",
                              "--literal", "--max-iterations", 5)
    labels = msseg.segment_mesh(V, F, 8, use_mean_shift=False, literal=True,
                                maximum_growth_iterations=5)
    np.testing.assert_array_equal(file_order(labels, report), expected)


def test_the_papers_seeding_gives_the_tools_labels(tool, fandisk, fandisk_path, tmp_path):
    V, F, report = fandisk
    expected, _ = tool_labels(tool, fandisk_path, tmp_path, "--charts", 9, "--seeding", "paper",
                              "--seed", 3)
    labels = msseg.segment_mesh(V, F, 9, seeding="paper", random_seed=3)
    np.testing.assert_array_equal(file_order(labels, report), expected)
    with pytest.raises(ValueError, match="seeding must be 'features' or 'paper'"):
        msseg.segment_mesh(V, F, 9, seeding="farthest")


def test_array_layouts_and_dtypes_give_the_same_labels(fandisk):
    V, F, _ = fandisk
    expected = msseg.segment_mesh(V, F, 10)
    wide = np.zeros((len(V), 6))
    wide[:, ::2] = V  # a strided view, not C-contiguous
    layouts = [
        (np.asfortranarray(V), np.asfortranarray(F)),
        (wide[:, ::2], F.astype(np.int32)),
        (V, F.astype(np.uint32)),
        (V.tolist(), F.tolist()),
    ]
    for v, f in layouts:
        np.testing.assert_array_equal(msseg.segment_mesh(v, f, 10), expected)


def test_float32_vertices_segment_as_their_float64_values(fandisk):
    V, F, _ = fandisk
    V32 = V.astype(np.float32)
    np.testing.assert_array_equal(msseg.segment_mesh(V32, F, 10),
                                  msseg.segment_mesh(V32.astype(np.float64), F, 10))


def test_thread_count_does_not_change_the_labels(fandisk):
    V, F, _ = fandisk
    np.testing.assert_array_equal(msseg.segment_mesh(V, F, 20, threads=1),
                                  msseg.segment_mesh(V, F, 20, threads=2))


def read_off_arrays(path):
    """V and F of a plain triangle OFF file, as written, without any repair."""
    lines = [line.split() for line in open(path) if line.strip() and not line.startswith("#")]
    vertices, faces = int(lines[1][0]), int(lines[1][1])
    V = np.array(lines[2:2 + vertices], dtype=float)
    F = np.array([row[1:4] for row in lines[2 + vertices:2 + vertices + faces]], dtype=np.int64)
    return V, F


def test_the_files_own_arrays_give_the_tools_labels(tool, fandisk_path, tmp_path):
    # The arrays go through the tool's repair, so the labels come in the file's face order.
    V, F = read_off_arrays(fandisk_path)
    expected, _ = tool_labels(tool, fandisk_path, tmp_path, "--charts", 20)
    np.testing.assert_array_equal(msseg.segment_mesh(V, F, 20), expected)


def test_read_mesh_arrays_rebuild_the_same_mesh(fandisk_path):
    V, F = read_off_arrays(fandisk_path)
    V2, F2, report = msseg.read_mesh(fandisk_path)
    assert report["actions"] == []
    np.testing.assert_array_equal(V2, V)
    np.testing.assert_array_equal(F2, F)


def test_the_gil_is_released_while_segmenting(fandisk):
    V, F, _ = fandisk
    start = time.perf_counter()
    msseg.segment_mesh(V, F, 20, threads=1)
    alone = time.perf_counter() - start
    worker = threading.Thread(target=msseg.segment_mesh, args=(V, F, 20), kwargs={"threads": 1})
    ticks = []
    worker.start()
    while worker.is_alive():
        ticks.append(time.perf_counter())
    worker.join()
    gaps = np.diff(ticks) if len(ticks) > 1 else [alone]
    # Holding the GIL would stop this loop for the whole C++ run.
    assert max(gaps) < 0.5 * alone, (max(gaps), alone)


def test_automatic_chart_count_gives_the_tools_labels(tool, fandisk, fandisk_path, tmp_path):
    V, F, report = fandisk
    expected, stats = tool_labels(tool, fandisk_path, tmp_path, "--charts", "auto",
                                  "--max-charts", 30)
    py_stats = {}
    labels = msseg.segment_mesh(V, F, 30, automatic_number_of_charts=True, statistics=py_stats)
    np.testing.assert_array_equal(file_order(labels, report), expected)
    assert py_stats["charts"] == stats["charts"] == stats["chart_count"]["chosen"]
    for key in ("maximum", "jumps", "patches", "counted_patches", "narrow_crease_patches"):
        assert py_stats["chart_count"][key] == stats["chart_count"][key], key
    with pytest.raises(ValueError, match="minimum_patch_share"):
        msseg.segment_mesh(V, F, 30, automatic_number_of_charts=True, minimum_patch_share=0)


def test_tiny_coordinates_give_the_labels_of_the_unscaled_mesh(fandisk):
    # A power of two scales exactly, and each step of the segmentation is relative to the
    # mesh's size, so 2^-266 (about 1e-80) must give the same labels, bit for bit. The
    # degeneracy test squared the cross product of two edges, which underflowed there.
    V, F, _ = fandisk
    stats, tiny_stats, decimal_stats = {}, {}, {}
    labels = msseg.segment_mesh(V, F, 20, statistics=stats)
    tiny = msseg.segment_mesh(V * 2.0**-266, F, 20, statistics=tiny_stats)
    np.testing.assert_array_equal(tiny, labels)
    assert tiny_stats["degenerate_faces"] == stats["degenerate_faces"] == 0
    # 1e-80 is no power of two: the coordinates round, but no face may turn degenerate
    msseg.segment_mesh(V * 1e-80, F, 20, statistics=decimal_stats)
    assert decimal_stats["degenerate_faces"] == 0
    # below what doubles can square: refused, saying so
    with pytest.raises(ValueError) as error:
        msseg.segment_mesh(V * 1e-120, F, 20)
    assert str(error.value) == ("the mesh is 1e-120 across (its bounding box's longest side), "
                                "below the supported size 1e-100 (rescale the mesh)")
