# evaluate gives the metrics of `msseg evaluate --json`, and the values the definitions give
# on segmentations built for it.
import json

import numpy as np
import pytest

import msseg
from conftest import cube, grid

KEYS = {"cut_discrepancy", "hamming_distance", "hamming_rm", "hamming_rf",
        "one_minus_rand_index", "global_consistency_error", "local_consistency_error"}


def test_a_segmentation_against_itself_scores_zero(fandisk):
    V, F, _ = fandisk
    labels = msseg.segment_mesh(V, F, 20)
    result = msseg.evaluate(V, F, labels, labels)
    assert result["faces"] == len(F) and result["segments"] == 20
    assert set(result["mean"]) == KEYS
    # Hamming sums areas in a different order on each side: zero up to rounding.
    assert all(value == pytest.approx(0, abs=1e-12) for value in result["mean"].values())


def test_one_segment_has_no_cut_discrepancy():
    # CD is undefined when either side has a single segment (no cut at all).
    V, F = grid(4)
    halves = (np.arange(len(F)) >= len(F) // 2).astype(int)
    result = msseg.evaluate(V, F, np.zeros(len(F), int), halves)
    assert result["mean"]["cut_discrepancy"] is None
    # One segment against two equal halves (an under-segmentation): every reference half lies
    # inside the one segment (Rm = 0), whose best-matching half leaves out half the area.
    assert result["mean"]["hamming_rm"] == pytest.approx(0.0)
    assert result["mean"]["hamming_rf"] == pytest.approx(0.5)


def test_labels_and_references_as_lists_and_2d_arrays():
    V, F = grid(3)
    halves = (np.arange(len(F)) >= len(F) // 2).astype(int)
    ones = np.zeros(len(F), int)
    as_list = msseg.evaluate(V, F, halves, [halves, ones])
    as_rows = msseg.evaluate(V, F, halves.tolist(), np.stack([halves, ones]))
    assert as_list == as_rows
    assert len(as_list["references"]) == 2
    assert as_list["references"][0]["metrics"]["hamming_distance"] == 0
    mean = np.mean([r["metrics"]["hamming_distance"] for r in as_list["references"]])
    assert as_list["mean"]["hamming_distance"] == pytest.approx(mean)


def test_the_tools_metrics(tool, fandisk, fandisk_path, tmp_path):
    V, F, report = fandisk
    assert report["actions"] == []  # F's rows are the file's faces, in order
    ours = msseg.segment_mesh(V, F, 20)
    other = msseg.segment_mesh(V, F, 12, chart_cost="mcgim")
    np.savetxt(tmp_path / "ours.seg", ours, fmt="%d")
    np.savetxt(tmp_path / "other.seg", other, fmt="%d")
    tool("evaluate", fandisk_path, tmp_path / "ours.seg", tmp_path / "other.seg", "--json",
         tmp_path / "metrics.json")
    expected = json.loads((tmp_path / "metrics.json").read_text())
    result = msseg.evaluate(V, F, ours, [other])
    assert result["mean"] == expected["mean"]
    assert result["references"][0]["metrics"] == expected["references"][0]["metrics"]
    assert result["segments"] == expected["segments"]


def rand_index_error(a, b):
    """1 - RI by its definition: the share of pairs of faces on which a and b disagree."""
    n, disagree = len(a), 0
    for i in range(n):
        for j in range(i + 1, n):
            disagree += (a[i] == a[j]) != (b[i] == b[j])
    return disagree / (n * (n - 1) / 2)


def test_rows_that_loading_removes_are_scored():
    # The cube's 12 rows, then each again reversed (duplicates) and one degenerate row (a
    # repeated index): the repair removes 13 rows, yet each keeps its own label. The prediction
    # agrees with the reference on the cube's rows only. Scored on the cube's faces alone, every
    # metric was 0.
    V, F = cube()
    F2 = np.vstack([F, F[:, ::-1], [[0, 0, 1]]])
    side = np.arange(len(F)) // 2
    reference = np.concatenate([side, side, [6]])
    prediction = np.concatenate([side, (side + 1) % 6, [0]])
    result = msseg.evaluate(V, F2, prediction, reference)
    assert result["faces"] == 25
    assert result["mean"]["one_minus_rand_index"] == pytest.approx(
        rand_index_error(prediction, reference), abs=1e-12)
    # by area (the degenerate row has none): as for the tool's 24 rows, half is matched
    assert result["mean"]["hamming_distance"] == pytest.approx(0.5, abs=1e-12)
    same = msseg.evaluate(V, F2, reference, reference)
    assert all(v == pytest.approx(0, abs=1e-12) for v in same["mean"].values() if v is not None)
