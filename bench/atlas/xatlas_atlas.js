// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Runs xatlas (the xatlas-web WebAssembly build, with its default chart, parameterization and
// pack options) on one triangle mesh and writes the result as OBJ: the input's positions, one
// `vt` per vertex of xatlas's output, `f v/vt` in the input's face order.
//
//   node xatlas_atlas.js INPUT.off|INPUT.obj OUTPUT.obj [timing.json]
//
// xatlas-web targets browsers: under Node it loads once `window` and `document` exist and the
// .wasm bytes are given as Module.wasmBinary. Its embind functions are createAtlas,
// createMesh(vertexCount, indexCount, normals, uvs) -> buffer offsets, addMesh, generateAtlas
// (all defaults), getMeshData(meshId) -> offsets of the new vertices' uv (in [0, 1]), of the
// new index buffer, and of the original vertex index of each corner; destroyAtlas.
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
  return {V: new Float32Array(V), F: new Uint32Array(F), positions: V};
}

async function main() {
  const [input, output, timing] = process.argv.slice(2);
  if (!input || !output) {
    console.error('usage: node xatlas_atlas.js INPUT OUTPUT.obj [timing.json]');
    process.exit(2);
  }
  global.window = {};
  global.document = {};
  const factory = require('xatlas-web');
  const wasm = fs.readFileSync(require.resolve('xatlas-web/dist/xatlas-web.wasm'));
  const start = process.hrtime.bigint();
  const m = await factory({wasmBinary: wasm, print: () => {}, printErr: () => {}}).ready;
  const mesh = readMesh(input);
  const loaded = process.hrtime.bigint();
  m.createAtlas();
  const info = m.createMesh(mesh.V.length / 3, mesh.F.length, false, false);
  m.HEAPF32.set(mesh.V, info.positionOffset / 4);
  m.HEAPU32.set(mesh.F, info.indexOffset / 4);
  const error = m.addMesh();
  if (error !== 0) throw new Error('xatlas addMesh failed with code ' + error);
  m.generateAtlas();
  const d = m.getMeshData(info.meshId);
  const generated = process.hrtime.bigint();
  const uv = m.HEAPF32.slice(d.uvOffset / 4, d.uvOffset / 4 + 2 * d.newVertexCount);
  const original = m.HEAPU32.slice(d.originalIndexOffset / 4,
                                   d.originalIndexOffset / 4 + d.newIndexCount);
  const index = m.HEAPU32.slice(d.indexOffset / 4, d.indexOffset / 4 + d.newIndexCount);
  m.destroyAtlas();
  const out = [];
  const p = mesh.positions;
  for (let v = 0; v < p.length / 3; ++v) out.push(`v ${p[3 * v]} ${p[3 * v + 1]} ${p[3 * v + 2]}`);
  for (let v = 0; v < d.newVertexCount; ++v) out.push(`vt ${uv[2 * v]} ${uv[2 * v + 1]}`);
  for (let f = 0; f < index.length / 3; ++f) {
    const c = [0, 1, 2].map(k => 3 * f + k);
    out.push('f ' + c.map(i => `${original[i] + 1}/${index[i] + 1}`).join(' '));
  }
  fs.writeFileSync(output, out.join('\n') + '\n');
  if (timing) {
    fs.writeFileSync(timing, JSON.stringify({
      load_seconds: Number(loaded - start) / 1e9,
      generate_seconds: Number(generated - loaded) / 1e9,
      faces: mesh.F.length / 3,
      uv_vertices: d.newVertexCount,
    }, null, 2) + '\n');
  }
}

main().catch(e => {
  console.error('xatlas_atlas: ' + (e && e.message ? e.message : e));
  process.exit(1);
});
