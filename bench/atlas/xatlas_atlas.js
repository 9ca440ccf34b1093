// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Runs xatlas (the xatlas-web 0.1.0 WebAssembly build, with its default chart, parameterization
// and pack options) on one triangle mesh and writes the result as OBJ: the input's positions,
// one `vt` per vertex of xatlas's output, `f v/vt` in the input's face order.
//
//   node xatlas_atlas.js INPUT.off|INPUT.obj OUTPUT.obj [report.json]
//
// How xatlas-web is driven (read from its embind registrations and checked on a cube):
// - it targets browsers; under Node it loads once `window` and `document` exist and the .wasm
//   bytes are given as Module.wasmBinary;
// - createAtlas(); createMesh(vertexCount, indexCount, hasNormals, hasUvs) returns
//   {meshId, indexOffset, positionOffset, ...}: byte offsets into the WASM heap where the
//   positions (3 float32 per vertex) and the indices go; addMesh(); generateAtlas() takes no
//   options (xatlas's defaults); destroyAtlas();
// - the indices are read as uint16 (xatlas's MeshDecl default, which the build keeps): a mesh of
//   more than 65,535 vertices is given as several meshes of one atlas, slabs of faces along the
//   longest side of the bounding box, so that xatlas's charts cannot cross a slab's side;
// - getMeshData(meshId) returns {newVertexCount, newIndexCount, indexOffset,
//   originalIndexOffset, uvOffset}: per corner a uint32 index into the new vertices, and per new
//   vertex the input vertex it copies (uint32) and its uv (2 float32), u divided by the atlas's
//   width and v by its height.
// A corner's new vertex copies the corner's input vertex, except on the faces xatlas ignores
// (those of area below about 1e-7 after the scaling below), whose corners point elsewhere;
// those faces are listed in the report (they get a copy of their vertices' UVs in the OBJ) and
// left out of the comparison. The report also gives xatlas's own chart count (the parts of the
// faces that share new vertices: xatlas gives each chart its own vertices), the chart of each
// face (-1 when ignored), and the charted faces whose UV triangle has no area.
'use strict';
const fs = require('fs');

function readMesh(path) {
  const text = fs.readFileSync(path, 'utf8');
  const V = [], F = [];
  if (/\.off$/i.test(path)) {
    const tokens = text.split('\n').map(l => l.replace(/#.*/, '')).join(' ').split(/\s+/)
      .filter(t => t.length);
    let i = tokens[0].toUpperCase() === 'OFF' ? 1 : 0;
    const nv = +tokens[i++], nf = +tokens[i++];
    i++;
    for (let k = 0; k < nv; ++k) V.push(+tokens[i++], +tokens[i++], +tokens[i++]);
    for (let k = 0; k < nf; ++k) {
      const n = +tokens[i++];
      const face = [];
      for (let j = 0; j < n; ++j) face.push(+tokens[i++]);
      for (let j = 1; j + 1 < n; ++j) F.push(face[0], face[j], face[j + 1]);
    }
  } else {
    for (const line of text.split('\n')) {
      const t = line.trim().split(/\s+/);
      if (t[0] === 'v') V.push(+t[1], +t[2], +t[3]);
      else if (t[0] === 'f') {
        const face = t.slice(1).map(s => parseInt(s.split('/')[0], 10) - 1);
        for (let j = 1; j + 1 < face.length; ++j) F.push(face[0], face[j], face[j + 1]);
      }
    }
  }
  return {V, F};
}

const maximumVertices = 65535; // uint16 indices

/// the faces in slabs along the bounding box's longest side, each with at most
/// `maximumVertices` vertices: a list of face lists.
function slabs(V, F) {
  const nf = F.length / 3;
  if (V.length / 3 <= maximumVertices) return [Array.from({length: nf}, (_, f) => f)];
  let axis = 0, longest = -1;
  for (let a = 0; a < 3; ++a) {
    let lo = Infinity, hi = -Infinity;
    for (let v = a; v < V.length; v += 3) { lo = Math.min(lo, V[v]); hi = Math.max(hi, V[v]); }
    if (hi - lo > longest) { longest = hi - lo; axis = a; }
  }
  const order = Array.from({length: nf}, (_, f) => f);
  const key = order.map(f => V[3 * F[3 * f] + axis] + V[3 * F[3 * f + 1] + axis] +
                             V[3 * F[3 * f + 2] + axis]);
  order.sort((a, b) => key[a] - key[b] || a - b);
  const parts = [];
  let part = [], used = new Set();
  for (const f of order) {
    const fresh = [0, 1, 2].filter(k => !used.has(F[3 * f + k])).length;
    if (used.size + fresh > maximumVertices) { parts.push(part); part = []; used = new Set(); }
    part.push(f);
    for (let k = 0; k < 3; ++k) used.add(F[3 * f + k]);
  }
  parts.push(part);
  for (const p of parts) p.sort((a, b) => a - b);
  return parts;
}

async function main() {
  const [input, output, report] = process.argv.slice(2);
  if (!input || !output) {
    console.error('usage: node xatlas_atlas.js INPUT OUTPUT.obj [report.json]');
    process.exit(2);
  }
  global.window = {};
  global.document = {};
  const factory = require('xatlas-web');
  const wasm = fs.readFileSync(require.resolve('xatlas-web/dist/xatlas-web.wasm'));
  const start = process.hrtime.bigint();
  const m = await factory({wasmBinary: wasm, print: () => {}, printErr: () => {}}).ready;
  const {V, F} = readMesh(input);
  const nf = F.length / 3;
  const loaded = process.hrtime.bigint();

  // xatlas ignores faces of area below a fixed epsilon (about 1e-7; 96 % of igea's faces at its
  // own scale): it is given the mesh centred and scaled to a bounding-box diagonal of 100, which
  // changes no measure of the comparison.
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let v = 0; v < V.length; ++v) {
    lo[v % 3] = Math.min(lo[v % 3], V[v]);
    hi[v % 3] = Math.max(hi[v % 3], V[v]);
  }
  const center = [0, 1, 2].map(k => (lo[k] + hi[k]) / 2);
  const scale = 100 / Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
  const parts = slabs(V, F).map(faces => {
    const local = new Map(), global = [];
    const index = new Uint16Array(3 * faces.length);
    faces.forEach((f, i) => {
      for (let k = 0; k < 3; ++k) {
        const v = F[3 * f + k];
        if (!local.has(v)) { local.set(v, global.length); global.push(v); }
        index[3 * i + k] = local.get(v);
      }
    });
    const positions = new Float32Array(3 * global.length);
    global.forEach((v, i) => {
      for (let k = 0; k < 3; ++k) positions[3 * i + k] = (V[3 * v + k] - center[k]) * scale;
    });
    return {faces, global, index, positions};
  });
  m.createAtlas();
  for (const p of parts) {
    const info = m.createMesh(p.global.length, p.index.length, false, false);
    m.HEAPF32.set(p.positions, info.positionOffset / 4);
    m.HEAPU16.set(p.index, info.indexOffset / 2);
    const error = m.addMesh();
    if (error !== 0) throw new Error('xatlas addMesh failed with code ' + error);
    p.meshId = info.meshId;
  }
  m.generateAtlas();
  const generated = process.hrtime.bigint();

  // Per input corner: its uv; per input face: its chart (numbered over all parts).
  const cornerVt = new Uint32Array(3 * nf), chart = new Int32Array(nf).fill(-1);
  const vt = [], ignored = [];
  let charts = 0;
  for (const p of parts) {
    const d = m.getMeshData(p.meshId);
    if (d.newIndexCount !== p.index.length) throw new Error('xatlas changed the index count');
    const index = m.HEAPU32.slice(d.indexOffset / 4, d.indexOffset / 4 + d.newIndexCount);
    const original = m.HEAPU32.slice(d.originalIndexOffset / 4,
                                     d.originalIndexOffset / 4 + d.newVertexCount);
    const uv = m.HEAPF32.slice(d.uvOffset / 4, d.uvOffset / 4 + 2 * d.newVertexCount);
    const copied = p.faces.map((f, i) => [0, 1, 2].every(k => {
      const c = index[3 * i + k];
      return c < d.newVertexCount && p.global[original[c]] === F[3 * f + k];
    }));
    // Charts: the faces xatlas charted, joined by a shared new vertex.
    const parent = Array.from({length: d.newVertexCount}, (_, i) => i);
    const find = a => { while (parent[a] !== a) a = parent[a] = parent[parent[a]]; return a; };
    for (let i = 0; i < p.faces.length; ++i)
      if (copied[i])
        for (let k = 1; k < 3; ++k) parent[find(index[3 * i + k])] = find(index[3 * i]);
    const number = new Map();
    const base = vt.length;
    for (let v = 0; v < d.newVertexCount; ++v) vt.push([uv[2 * v], uv[2 * v + 1]]);
    const copy = new Map(); // input vertex -> its lowest new vertex, for ignored faces
    for (let v = d.newVertexCount - 1; v >= 0; --v) copy.set(p.global[original[v]], base + v);
    p.faces.forEach((f, i) => {
      if (!copied[i]) { // a face xatlas ignored: its corners point to other vertices
        ignored.push(f);
        for (let k = 0; k < 3; ++k) cornerVt[3 * f + k] = copy.get(F[3 * f + k]) ?? 0;
        return;
      }
      for (let k = 0; k < 3; ++k) cornerVt[3 * f + k] = base + index[3 * i + k];
      const root = find(index[3 * i]);
      if (!number.has(root)) number.set(root, charts + number.size);
      chart[f] = number.get(root);
    });
    charts += number.size;
  }
  m.destroyAtlas();

  // Faces xatlas ignored (it drops faces of tiny area): their share of the surface.
  const area = f => {
    const p = [0, 1, 2].map(k => V.slice(3 * F[3 * f + k], 3 * F[3 * f + k] + 3));
    const u = [0, 1, 2].map(i => p[1][i] - p[0][i]), w = [0, 1, 2].map(i => p[2][i] - p[0][i]);
    return Math.hypot(u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                      u[0] * w[1] - u[1] * w[0]) / 2;
  };
  let total = 0, ignoredArea = 0, zeroUvArea = 0;
  for (let f = 0; f < nf; ++f) total += area(f);
  for (const f of ignored) ignoredArea += area(f);
  for (let f = 0; f < nf; ++f) {
    if (chart[f] < 0) continue;
    const [a, b, c] = [0, 1, 2].map(k => vt[cornerVt[3 * f + k]]);
    if (area(f) > 0 && (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]) === 0)
      ++zeroUvArea;
  }

  const out = [];
  for (let v = 0; v < V.length / 3; ++v) out.push(`v ${V[3 * v]} ${V[3 * v + 1]} ${V[3 * v + 2]}`);
  for (const t of vt) out.push(`vt ${t[0]} ${t[1]}`);
  for (let f = 0; f < nf; ++f)
    out.push('f ' + [0, 1, 2].map(k => `${F[3 * f + k] + 1}/${cornerVt[3 * f + k] + 1}`).join(' '));
  fs.writeFileSync(output, out.join('\n') + '\n');
  if (report) {
    fs.writeFileSync(report, JSON.stringify({
      faces: nf,
      meshes: parts.length,
      charts,
      chart_of_face: Array.from(chart),
      uv_vertices: vt.length,
      ignored_faces: ignored,
      ignored_area_share: ignoredArea / total,
      charted_faces_of_zero_uv_area: zeroUvArea,
      load_seconds: Number(loaded - start) / 1e9,
      generate_seconds: Number(generated - loaded) / 1e9,
    }) + '\n');
  }
}

main().catch(e => {
  console.error('xatlas_atlas: ' + (e && e.message ? e.message : e));
  process.exit(1);
});
