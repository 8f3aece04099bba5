// The peer of `shrt inspect --format json` in glTF-Transform: every node's local transform
// as translation, quaternion, Euler angles (xyz, extrinsic, degrees) and scale, with its
// determinant, the error of the TRS composed again against the matrix, and flags, written
// as one JSON document. glTF-Transform decomposes a node's matrix as it reads the file (its
// MathUtils.decompose, three.js's method); it has no shear, so that part of shrt's work is
// not done here.
//   node gltf_transform_inspect.js NODE_MODULES_DIR IN
'use strict';
const path = require('path');
const modules = process.argv[2];
const { NodeIO, MathUtils } = require(path.join(modules, '@gltf-transform/core'));
const { ALL_EXTENSIONS } = require(path.join(modules, '@gltf-transform/extensions'));

const deg = 180 / Math.PI;

// Extrinsic x, then y, then z (R = Rz Ry Rx) from a unit quaternion's rotation matrix.
function eulerXyz([x, y, z, w]) {
  const r00 = 1 - 2 * (y * y + z * z), r10 = 2 * (x * y + w * z), r20 = 2 * (x * z - w * y);
  const r21 = 2 * (y * z + w * x), r22 = 1 - 2 * (x * x + y * y);
  const b = Math.asin(Math.max(-1, Math.min(1, -r20)));
  return [Math.atan2(r21, r22) * deg, b * deg, Math.atan2(r10, r00) * deg];
}

function determinant(m) {
  return m[0] * (m[5] * m[10] - m[6] * m[9]) - m[4] * (m[1] * m[10] - m[2] * m[9]) + m[8] * (m[1] * m[6] - m[2] * m[5]);
}

(async () => {
  const io = new NodeIO().registerExtensions(ALL_EXTENSIONS);
  const file = process.argv[3];
  const jsonDoc = await io.readAsJSON(file);
  const raw = jsonDoc.json.nodes || [];
  const doc = await io.readJSON(jsonDoc);
  const parents = new Array(raw.length).fill(null);
  raw.forEach((n, i) => (n.children || []).forEach((c) => (parents[c] = i)));
  const composed = new Array(16);
  const nodes = doc.getRoot().listNodes().map((node, i) => {
    const t = node.getTranslation(), q = node.getRotation(), s = node.getScale();
    const m = raw[i].matrix || MathUtils.compose(t, q, s, new Array(16));
    MathUtils.compose(t, q, s, composed);
    const error = Math.max(...m.map((v, k) => Math.abs(v - composed[k])));
    const flags = [];
    if (Math.abs(s[0] - s[1]) > 1e-9 || Math.abs(s[1] - s[2]) > 1e-9) flags.push('non_uniform_scale');
    if (determinant(m) < 0) flags.push('reflection');
    return {
      index: i,
      name: node.getName() || null,
      parent: parents[i],
      source: raw[i].matrix ? 'matrix' : raw[i].translation || raw[i].rotation || raw[i].scale ? 'trs' : 'none',
      translation: t,
      rotation: { quaternion: q, euler: { xyz: eulerXyz(q) } },
      scale: s,
      determinant: determinant(m),
      reconstruction_error: error,
      flags,
    };
  });
  const report = { files: [{ file: path.basename(file), format: path.extname(file).slice(1), nodes }] };
  process.stdout.write(JSON.stringify(report, null, 2) + '\n');
})().catch((e) => {
  console.error(e);
  process.exit(1);
});
