// The peer of `shrt lint DIR` in the Khronos glTF-Validator: every .glb and .gltf file of
// DIR (not recursive) validated one after the other in this one Node process, external
// buffers read from DIR. Prints one line with the files and the issues counted.
//   node gltf_validator_all.js NODE_MODULES_DIR DIR
'use strict';
const fs = require('fs');
const path = require('path');
const validator = require(path.join(process.argv[2], 'gltf-validator'));
const dir = process.argv[3];

(async () => {
  const files = fs.readdirSync(dir).filter((f) => /\.(glb|gltf)$/i.test(f)).sort();
  const totals = { errors: 0, warnings: 0, infos: 0 };
  for (const f of files) {
    const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(path.join(dir, f))), {
      uri: f,
      maxIssues: 100,
      externalResourceFunction: (uri) => fs.promises.readFile(path.join(dir, decodeURIComponent(uri)))
        .then((data) => new Uint8Array(data)),
    });
    totals.errors += report.issues.numErrors;
    totals.warnings += report.issues.numWarnings;
    totals.infos += report.issues.numInfos;
  }
  console.log(`${files.length} files: ${totals.errors} errors, ${totals.warnings} warnings, ${totals.infos} infos`);
})().catch((e) => {
  console.error(e);
  process.exit(1);
});
