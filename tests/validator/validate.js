// node validate.js FILE [MAX_ERRORS]: validates FILE with the Khronos glTF-Validator,
// loading external resources from FILE's folder. Prints one line:
//   FILE: N errors, N warnings, N infos[: CODE at POINTER, ...]
// and exits 0 when there are no more errors than MAX_ERRORS (default 0), 1 otherwise.
'use strict';
const fs = require('fs');
const path = require('path');
const validator = require('gltf-validator');

const file = process.argv[2];
const maxErrors = Number(process.argv[3] || 0);
const folder = path.dirname(file);

validator
  .validateBytes(new Uint8Array(fs.readFileSync(file)), {
    uri: path.basename(file),
    maxIssues: 100,
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        fs.readFile(path.join(folder, decodeURIComponent(uri)), (err, data) =>
          err ? reject(err.toString()) : resolve(new Uint8Array(data)));
      }),
  })
  .then((report) => {
    const i = report.issues;
    const errors = i.messages.filter((m) => m.severity === 0);
    const detail = errors.map((m) => `${m.code} at ${m.pointer || '-'}`).join(', ');
    console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos` +
                (detail ? `: ${detail}` : ''));
    process.exit(i.numErrors > maxErrors ? 1 : 0);
  })
  .catch((e) => {
    console.log(`${file}: validator failed: ${e}`);
    process.exit(2);
  });
