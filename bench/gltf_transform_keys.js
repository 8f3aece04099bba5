// The peer of `shrt inspect --animations --keys --format jsonl` in glTF-Transform: one JSON
// line a key of every animation channel, with the file, format and convention, the channel's
// animation, index, node, path and interpolation, the key's index and time and its value
// (for CUBICSPLINE also its in- and out-tangents); a rotation as its quaternion and its Euler
// angles (xyz, extrinsic, degrees), each key converted alone: the angles are those of the
// key's rotation in their principal ranges, not a continuous curve (no unwrapping of 360
// degree jumps, no choice between the two solutions, nothing kept at gimbal lock).
//   node gltf_transform_keys.js NODE_MODULES_DIR IN
'use strict';
const path = require('path');
const fs = require('fs');
const modules = process.argv[2];
const { NodeIO } = require(path.join(modules, '@gltf-transform/core'));
const { ALL_EXTENSIONS } = require(path.join(modules, '@gltf-transform/extensions'));

const deg = 180 / Math.PI;
// The convention of shrt's defaults, as its lines give it: xyz, extrinsic, degrees.
const convention = { order: ['xyz'], frame: 'extrinsic', unit: 'deg', reflection: 'auto' };

// Extrinsic x, then y, then z (R = Rz Ry Rx) from the rotation matrix of a quaternion,
// normalised first (a float quaternion is unit only to about 1e-7).
function eulerXyz(qx, qy, qz, qw) {
  const n = Math.hypot(qx, qy, qz, qw), x = qx / n, y = qy / n, z = qz / n, w = qw / n;
  const r00 = 1 - 2 * (y * y + z * z), r10 = 2 * (x * y + w * z), r20 = 2 * (x * z - w * y);
  const r21 = 2 * (y * z + w * x), r22 = 1 - 2 * (x * x + y * y);
  const b = Math.asin(Math.max(-1, Math.min(1, -r20)));
  return [Math.atan2(r21, r22) * deg, b * deg, Math.atan2(r10, r00) * deg];
}

// An accessor's elements as numbers, normalized integers decoded (getElement does that).
function values(accessor) {
  if (!accessor.getNormalized()) return accessor.getArray();
  const n = accessor.getCount(), size = accessor.getElementSize(), out = new Float64Array(n * size), e = [];
  for (let i = 0; i < n; ++i) out.set(accessor.getElement(i, e), i * size);
  return out;
}

// Lines are gathered and written a few MB at a time (synchronously: a file or pipe).
let chunk = [], chunkBytes = 0;
function emit(line) {
  chunk.push(line);
  chunkBytes += line.length + 1;
  if (chunkBytes >= 1 << 22) flush();
}
function flush() {
  if (chunk.length) fs.writeSync(1, chunk.join('\n') + '\n');
  chunk = [], chunkBytes = 0;
}

(async () => {
  const io = new NodeIO().registerExtensions(ALL_EXTENSIONS);
  const file = process.argv[3];
  const format = path.extname(file).slice(1).toLowerCase();
  const doc = await io.read(file);
  const root = doc.getRoot();
  const nodeIndex = new Map(root.listNodes().map((n, i) => [n, i]));
  root.listAnimations().forEach((animation, a) => {
    animation.listChannels().forEach((channel, c) => {
      const sampler = channel.getSampler();
      const target = channel.getTargetNode();
      const node = target ? nodeIndex.get(target) : null;
      const p = channel.getTargetPath();
      const interpolation = sampler.getInterpolation() || 'LINEAR';
      const times = values(sampler.getInput()), output = sampler.getOutput();
      const v = values(output), width = output.getElementSize(), cubic = interpolation === 'CUBICSPLINE';
      const valueKey = ['translation', 'rotation', 'scale', 'weights'].includes(p) ? p : 'value';
      for (let k = 0; k < times.length; ++k) {
        const at = cubic ? (3 * k + 1) * width : k * width;
        const value = Array.from(v.subarray(at, at + width));
        const line = { file, format, convention, animation: a, channel: c, node, path: p, interpolation, key: k, time: times[k] };
        line[valueKey] = p === 'rotation' ? { quaternion: value, euler: { xyz: eulerXyz(...value) } } : value;
        if (cubic) {
          line.in_tangent = Array.from(v.subarray(at - width, at));
          line.out_tangent = Array.from(v.subarray(at + width, at + 2 * width));
        }
        emit(JSON.stringify(line));
      }
    });
  });
  flush();
})().catch((e) => {
  console.error(e);
  process.exit(1);
});
