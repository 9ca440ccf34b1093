# Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
"""The atlas benchmark: msseg atlas against xatlas on the same meshes, as ratios in one run.

For each mesh, xatlas (xatlas_atlas.js, its default options) runs first; its charts are the
UV-connected parts of its output. msseg atlas then runs with as many segmentation charts as
xatlas made (its stretch splits add a few). Both atlases are scored by the same C++ function,
msseg::compute_atlas_metrics (ours in --stats, xatlas's through msseg.atlas_metrics), and both
runs are timed whole, as processes, with /usr/bin/time.

  PYTHONPATH=build/python python3 bench/atlas/compare_with_xatlas.py build/msseg MESH... > table.md
"""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

import msseg

HERE = os.path.dirname(os.path.abspath(__file__))


def read_obj_with_uv(path):
    """V (n x 3), F (m x 3), per-corner uv (3m x 2), per-corner vt numbers (m x 3)."""
    V, T, F, FT = [], [], [], []
    with open(path) as f:
        for line in f:
            t = line.split()
            if not t:
                continue
            if t[0] == 'v':
                V.append([float(x) for x in t[1:4]])
            elif t[0] == 'vt':
                T.append([float(x) for x in t[1:3]])
            elif t[0] == 'f':
                corners = [c.split('/') for c in t[1:4]]
                F.append([int(c[0]) - 1 for c in corners])
                FT.append([int(c[1]) - 1 for c in corners])
    T, FT = np.array(T), np.array(FT)
    return np.array(V), np.array(F), T[FT.reshape(-1)], FT


def uv_charts(F, FT):
    """charts as UV-connected parts: faces across an edge whose two ends share their vt."""
    parent = list(range(len(F)))

    def find(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    seen = {}
    for f in range(len(F)):
        for k in range(3):
            a, b = F[f][k], F[f][(k + 1) % 3]
            key = (min(a, b), max(a, b))
            ends = {F[f][k]: FT[f][k], F[f][(k + 1) % 3]: FT[f][(k + 1) % 3]}
            if key in seen:
                g, other = seen[key]
                if other == ends:
                    parent[find(f)] = find(g)
            else:
                seen[key] = (f, ends)
    roots = {}
    return np.array([roots.setdefault(find(f), len(roots)) for f in range(len(F))])


def timed(command):
    """runs `command`, returns its wall-clock seconds as /usr/bin/time measures it."""
    with tempfile.NamedTemporaryFile(suffix='.time') as t:
        subprocess.run(['/usr/bin/time', '-f', '%e', '-o', t.name] + command, check=True,
                       stdout=subprocess.DEVNULL)
        return float(open(t.name).read().split()[-1])


def main():
    tool, meshes = sys.argv[1], sys.argv[2:]
    work = tempfile.mkdtemp(prefix='msseg-atlas-bench-')
    rows = []
    for mesh in meshes:
        name = os.path.splitext(os.path.basename(mesh))[0]
        x_obj = os.path.join(work, name + '.xatlas.obj')
        x_seconds = timed(['node', os.path.join(HERE, 'xatlas_atlas.js'), mesh, x_obj])
        V, F, uv, FT = read_obj_with_uv(x_obj)
        x_charts = uv_charts(F, FT)
        x = msseg.atlas_metrics(V, F, uv, x_charts)
        ours_obj = os.path.join(work, name + '.msseg.obj')
        stats = os.path.join(work, name + '.json')
        ours_seconds = timed([tool, 'atlas', mesh, '-o', ours_obj, '--charts',
                              str(int(x_charts.max()) + 1), '--stats', stats, '--quiet'])
        ours = json.load(open(stats))['metrics']
        rows.append((name, len(F), x, x_seconds, ours, ours_seconds))
        print(f'{name}: done', file=sys.stderr)
    print('| mesh | faces | charts (xatlas / ours) | L2 stretch (xatlas / ours, ratio) '
          '| packing (xatlas / ours) | seams on creases > 30 deg (xatlas / ours) '
          '| flips, overlapping charts (ours) | seconds (xatlas / ours) |')
    print('|---|---|---|---|---|---|---|---|')
    for name, faces, x, xs, o, os_ in rows:
        print(f"| {name} | {faces} | {x['charts']} / {o['charts']} | {x['l2_stretch']:.3f} / "
              f"{o['l2_stretch']:.3f} ({o['l2_stretch'] / x['l2_stretch']:.3f}) | "
              f"{x['packing_efficiency']:.3f} / {o['packing_efficiency']:.3f} | "
              f"{x['seam_share_on_creases']:.3f} / {o['seam_share_on_creases']:.3f} | "
              f"{o['flipped_triangles']}, {o['overlapping_charts']} | {xs:.1f} / {os_:.1f} |")


if __name__ == '__main__':
    main()
