# Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
"""The atlas benchmark: msseg atlas against xatlas on the same meshes, as ratios in one run.

For each mesh, xatlas (xatlas_atlas.js, its default options) runs first and reports its chart
count. msseg atlas then runs at about as many charts: it starts with as many segmentation
charts as xatlas made, and since its disk and stretch splits add charts, it runs again (at most
twice more) with the segmentation count scaled by xatlas's count over its own, keeping the run
whose atlas chart count is nearest xatlas's. Both atlases are scored by the same C++ function,
msseg::compute_atlas_metrics (ours in --stats, xatlas's through msseg.atlas_metrics), and both
runs are timed whole, as processes, with /usr/bin/time (wall clock, and user + system CPU
seconds: the CPU time is the fairer figure on a machine shared with other jobs).

xatlas's UVs come divided by its atlas's width and by its height, which differ; its stretch and
angle distortion are measured after u is scaled by the factor that minimises its L2 stretch
(sqrt(P / Q), P and Q the area-weighted sums of |dS/du|^2 and |dS/dv|^2, exact when its charts
are conformal), its packing efficiency, flips, overlaps and seams on its UVs as given (an axis
scaling changes none of them). The faces xatlas leaves out of every chart, and those whose UV
triangle has no area, are left out of its measures and counted.

  PYTHONPATH=build/python /usr/bin/python3 bench/atlas/compare_with_xatlas.py [--work DIR] \\
      build/msseg MESH... > table.md

With --work DIR, the runs' files stay in DIR, and an xatlas run found there is reused (xatlas
takes minutes per mesh on 2 shared cores).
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
    """V (n x 3), F (m x 3), per-corner uv (3m x 2)."""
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
    return np.array(V), np.array(F), T[FT.reshape(-1)]


def timed(command):
    """runs `command`; returns its wall-clock and CPU (user + system) seconds."""
    with tempfile.NamedTemporaryFile(suffix='.time') as t:
        subprocess.run(['/usr/bin/time', '-f', '%e %U %S', '-o', t.name] + command, check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        wall, user, system = (float(x) for x in open(t.name).read().split()[-3:])
        return wall, user + system


def uv_areas(uv):
    a, b, c = uv[0::3], uv[1::3], uv[2::3]
    return ((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) *
            (b[:, 1] - a[:, 1])) / 2


def l2_best_u_scale(V, F, uv):
    """the factor on u that minimises the L2 stretch: sqrt(P / Q)."""
    q = V[F]  # m x 3 x 3
    u, v = uv[:, 0].reshape(-1, 3), uv[:, 1].reshape(-1, 3)
    two_a = (u[:, 1] - u[:, 0]) * (v[:, 2] - v[:, 0]) - (u[:, 2] - u[:, 0]) * (v[:, 1] - v[:, 0])
    ss = (q[:, 0] * (v[:, 1] - v[:, 2])[:, None] + q[:, 1] * (v[:, 2] - v[:, 0])[:, None] +
          q[:, 2] * (v[:, 0] - v[:, 1])[:, None]) / two_a[:, None]
    st = (q[:, 0] * (u[:, 2] - u[:, 1])[:, None] + q[:, 1] * (u[:, 0] - u[:, 2])[:, None] +
          q[:, 2] * (u[:, 1] - u[:, 0])[:, None]) / two_a[:, None]
    area3 = np.linalg.norm(np.cross(q[:, 1] - q[:, 0], q[:, 2] - q[:, 0]), axis=1) / 2
    return np.sqrt(np.sum(area3 * np.sum(ss * ss, 1)) / np.sum(area3 * np.sum(st * st, 1)))


def xatlas_metrics(V, F, uv, report):
    chart = np.array(report['chart_of_face'])
    kept = (chart >= 0) & (uv_areas(uv) != 0)
    corners = np.repeat(kept, 3)
    Fk, uvk, ck = F[kept], uv[corners], chart[kept]
    x = msseg.atlas_metrics(V, Fk, uvk, ck)
    scaled = uvk.copy()
    scale = l2_best_u_scale(V, Fk, uvk)
    scaled[:, 0] *= scale
    s = msseg.atlas_metrics(V, Fk, scaled, ck)
    for key in ('l2_stretch', 'linf_stretch', 'angle_distortion_degrees'):
        x[key] = s[key]
    x['charts'] = report['charts']
    x['faces_left_out'] = int(np.count_nonzero(~kept))
    x['u_scale'] = float(scale)
    return x


def run_xatlas(mesh, work):
    """xatlas's OBJ, report and times for `mesh`, kept in `work`: a run left there is reused."""
    name = os.path.splitext(os.path.basename(mesh))[0]
    x_obj, x_json, x_time = (os.path.join(work, name + '.xatlas' + e)
                             for e in ('.obj', '.json', '.time'))
    if not os.path.exists(x_time):
        t = timed(['node', os.path.join(HERE, 'xatlas_atlas.js'), mesh, x_obj, x_json])
        with open(x_time, 'w') as f:
            f.write(f'{t[0]} {t[1]}\n')
    return x_obj, json.load(open(x_json)), tuple(float(x) for x in open(x_time).read().split())


def main():
    args = sys.argv[1:]
    work = tempfile.mkdtemp(prefix='msseg-atlas-bench-')
    if args and args[0] == '--work':
        work = args[1]
        os.makedirs(work, exist_ok=True)
        args = args[2:]
    tool, meshes = args[0], args[1:]
    rows = []
    for mesh in meshes:
        name = os.path.splitext(os.path.basename(mesh))[0]
        x_obj, report, x_time = run_xatlas(mesh, work)
        V, F, uv = read_obj_with_uv(x_obj)
        x = xatlas_metrics(V, F, uv, report)
        target = report['charts']
        ours_obj = os.path.join(work, name + '.msseg.obj')
        stats = os.path.join(work, name + '.json')
        best = None
        segments = target
        for attempt in range(3):
            t = timed([tool, 'atlas', mesh, '-o', ours_obj, '--charts', str(segments), '--stats',
                       stats, '--quiet'])
            s = json.load(open(stats))
            if best is None or abs(s['charts'] - target) < abs(best[0]['charts'] - target):
                best = (s, t, segments)
            if abs(s['charts'] - target) <= 0.1 * target:
                break
            segments = max(1, round(segments * target / s['charts']))
        s, t, segments = best
        rows.append((name, len(F), x, x_time, s['metrics'], t, segments))
        print(f'{name}: xatlas {target} charts, ours {s["charts"]} from {segments}',
              file=sys.stderr)
    print('| mesh | faces | charts: xatlas / ours (segmentation) | L2 stretch: xatlas / ours '
          '(ratio) | packing: xatlas / ours (difference) | seams on creases > 30 deg: xatlas / '
          'ours | flips, overlapping charts: xatlas / ours | seconds wall, CPU: xatlas / ours |')
    print('|---|---|---|---|---|---|---|---|')
    for name, faces, x, xt, o, ot, segments in rows:
        left_out = f" ({x['faces_left_out']} faces left out)" if x['faces_left_out'] else ''
        print(f"| {name} | {faces} | {x['charts']} / {o['charts']} ({segments}) | "
              f"{x['l2_stretch']:.3f} / {o['l2_stretch']:.3f} "
              f"({o['l2_stretch'] / x['l2_stretch']:.3f}) | "
              f"{x['packing_efficiency']:.3f} / {o['packing_efficiency']:.3f} "
              f"({o['packing_efficiency'] - x['packing_efficiency']:+.3f}) | "
              f"{x['seam_share_on_creases']:.3f} / {o['seam_share_on_creases']:.3f} | "
              f"{x['flipped_triangles']}, {x['overlapping_charts']}{left_out} / "
              f"{o['flipped_triangles']}, {o['overlapping_charts']} | "
              f"{xt[0]:.1f}, {xt[1]:.1f} / {ot[0]:.1f}, {ot[1]:.1f} |")


if __name__ == '__main__':
    main()
