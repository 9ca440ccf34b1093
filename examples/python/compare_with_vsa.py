#!/usr/bin/env python3
"""Segments a CGAL mesh with three settings of msseg, and with CGAL's VSA where the msseg tool
is at hand, scores them against one another with msseg.evaluate, and saves a picture.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/compare_with_vsa.py \
        [MESH] [OUT.png] [--charts N]

MESH defaults to CGAL's fandisk (build/cgal-data/data/meshes/fandisk.off). The picture goes
through matplotlib when it is installed, else through `msseg render`; without either, the
example says so and skips it. VSA's labels come from `msseg compare --methods vsa
--save-labels DIR` (the tool: $MSSEG_TOOL, else build/msseg).
"""
import argparse
import os
import pathlib
import subprocess
import sys
import tempfile
import time

import numpy as np

import msseg

ROOT = pathlib.Path(__file__).resolve().parents[2]


def find_tool():
    path = pathlib.Path(os.environ.get("MSSEG_TOOL", ROOT / "build/msseg"))
    return path if path.exists() else None


def vsa_labels(tool, mesh_path, charts, folder):
    """CGAL's Variational_shape_approximation as `msseg compare` runs it, in file face order."""
    subprocess.run([str(tool), "compare", mesh_path, "--charts", str(charts), "--methods", "vsa",
                    "--save-labels", folder], check=True, capture_output=True)
    return np.loadtxt(pathlib.Path(folder) / "vsa.seg", dtype=np.int64)


def save_seg(path, labels):
    np.savetxt(path, labels, fmt="%d")


def picture_with_matplotlib(V, F, segmentations, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    figure = plt.figure(figsize=(4 * len(segmentations), 4))
    colours = plt.get_cmap("tab20")
    for i, (name, labels) in enumerate(segmentations.items()):
        axes = figure.add_subplot(1, len(segmentations), i + 1, projection="3d")
        axes.add_collection3d(Poly3DCollection(V[F], facecolors=colours(labels % 20)))
        low, high = V.min(axis=0), V.max(axis=0)
        axes.auto_scale_xyz(*zip(low, high))
        axes.set_title(f"{name}: {len(np.unique(labels))} charts")
        axes.set_axis_off()
    figure.savefig(out, dpi=100, bbox_inches="tight")


def picture_with_tool(tool, mesh_path, segmentations, file_order, out):
    """one panel per segmentation, side by side, through `msseg render`."""
    with tempfile.TemporaryDirectory() as folder:
        paths = []
        for i, labels in enumerate(segmentations.values()):
            paths.append(str(pathlib.Path(folder) / f"{i}.seg"))
            save_seg(paths[-1], labels[file_order])
        subprocess.run([str(tool), "render", mesh_path, *paths, "-o", out, "--size", "1500x500"],
                       check=True, capture_output=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("mesh", nargs="?",
                        default=str(ROOT / "build/cgal-data/data/meshes/fandisk.off"))
    parser.add_argument("picture", nargs="?", default="compare_with_vsa.png")
    parser.add_argument("--charts", type=int, default=20)
    args = parser.parse_args()

    V, F, report = msseg.read_mesh(args.mesh)
    repairs = "; ".join(report["actions"]) or "no repairs"
    print(f"{args.mesh}: {len(V)} vertices, {len(F)} faces; {repairs}")
    file_order = report["input_face_to_face"]  # mesh face of each face of the file

    start = time.perf_counter()
    segmentations = {
        "default (crease-concavity)": msseg.segment_mesh(V, F, args.charts),
        "feature (eq. 3)": msseg.segment_mesh(V, F, args.charts, chart_cost="feature"),
        "mcgim (eq. 4)": msseg.segment_mesh(V, F, args.charts, chart_cost="mcgim"),
    }
    print(f"three msseg settings: {time.perf_counter() - start:.2f} s")
    tool = find_tool()
    if tool:
        with tempfile.TemporaryDirectory() as folder:
            vsa = vsa_labels(tool, args.mesh, args.charts, folder)
        # VSA's labels follow the file's faces; evaluate wants them per row of F.
        per_row = np.zeros(len(F), dtype=np.int64)
        per_row[file_order] = vsa
        segmentations["CGAL VSA"] = per_row
    else:
        print("no msseg tool found (set MSSEG_TOOL): VSA left out")

    names = list(segmentations)
    reference = segmentations[names[0]]
    print(f"\nagainst {names[0]}:      HD    1-RI     GCE     LCE      CD")
    for name in names[1:]:
        m = msseg.evaluate(V, F, segmentations[name], reference)["mean"]
        cd = m["cut_discrepancy"]
        print(f"  {name:<22} {m['hamming_distance']:7.3f} {m['one_minus_rand_index']:7.3f} "
              f"{m['global_consistency_error']:7.3f} {m['local_consistency_error']:7.3f} "
              f"{'n/a' if cd is None else f'{cd:7.3f}'}")

    try:
        picture_with_matplotlib(V, F, segmentations, args.picture)
        print(f"\nwrote {args.picture} (matplotlib)")
    except ImportError:
        if tool:
            picture_with_tool(tool, args.mesh, segmentations, file_order, args.picture)
            print(f"\nwrote {args.picture} ({', '.join(names)}; through `msseg render`, "
                  "matplotlib is not installed)")
        else:
            print("\nno picture: matplotlib is not installed and the msseg tool was not found")
    return 0


if __name__ == "__main__":
    sys.exit(main())
