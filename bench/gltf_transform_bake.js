// The peer of `shrt bake` in glTF-Transform: every node's transform pushed into its mesh
// and children with clearNodeTransform(), parents first, then the file written again.
//   node gltf_transform_bake.js NODE_MODULES_DIR IN OUT
'use strict';
const path = require('path');
const modules = process.argv[2];
const { NodeIO } = require(path.join(modules, '@gltf-transform/core'));
const { ALL_EXTENSIONS } = require(path.join(modules, '@gltf-transform/extensions'));
const { clearNodeTransform } = require(path.join(modules, '@gltf-transform/functions'));

(async () => {
  const io = new NodeIO().registerExtensions(ALL_EXTENSIONS);
  const doc = await io.read(process.argv[3]);
  const visit = (node) => {
    clearNodeTransform(node);
    for (const child of node.listChildren()) visit(child);
  };
  for (const scene of doc.getRoot().listScenes()) for (const root of scene.listChildren()) visit(root);
  await io.write(process.argv[4], doc);
})().catch((e) => {
  console.error(e);
  process.exit(1);
});
