// node gltf_bytes.js WHAT FILE N: writes to standard output the bytes of a .gltf or .glb
// that the shell tests compare:
//   image FILE N    image N's bytes (from its bufferView, data URI or file)
//   meshopt FILE N  the compressed data bufferView N's EXT_meshopt_compression names
//   json FILE       the JSON (a GLB's JSON chunk)
'use strict';
const fs = require('fs');
const path = require('path');

const [what, file, n] = process.argv.slice(2);
const bytes = fs.readFileSync(file);
let doc, bin = null;
if (bytes.toString('latin1', 0, 4) === 'glTF') {
  const jsonLength = bytes.readUInt32LE(12);
  doc = JSON.parse(bytes.toString('utf8', 20, 20 + jsonLength));
  const binAt = 20 + jsonLength;
  if (binAt < bytes.length) bin = bytes.subarray(binAt + 8, binAt + 8 + bytes.readUInt32LE(binAt));
} else {
  doc = JSON.parse(bytes.toString('utf8'));
}

function fromUri(uri) {
  if (uri.startsWith('data:')) return Buffer.from(uri.slice(uri.indexOf(',') + 1), 'base64');
  return fs.readFileSync(path.join(path.dirname(file), decodeURIComponent(uri)));
}
function buffer(i) {
  const b = doc.buffers[i];
  if (b.uri !== undefined) return fromUri(b.uri);
  if (i === 0 && bin) return bin;
  throw new Error(`buffers[${i}] has no data`);
}
function range(ref) {
  const at = ref.byteOffset || 0;
  return buffer(ref.buffer).subarray(at, at + ref.byteLength);
}

let out;
if (what === 'json') {
  out = Buffer.from(JSON.stringify(doc));
} else if (what === 'image') {
  const image = doc.images[Number(n)];
  out = image.uri !== undefined ? fromUri(image.uri) : range(doc.bufferViews[image.bufferView]);
} else if (what === 'meshopt') {
  out = range(doc.bufferViews[Number(n)].extensions.EXT_meshopt_compression);
} else {
  throw new Error(`unknown: ${what}`);
}
process.stdout.write(out);
