// node validate.js FILE [MAX_ERRORS]: validates FILE with the Khronos glTF-Validator,
// loading external resources from FILE's folder. Prints one line:
//   FILE: N errors, N warnings, N infos[: CODE at POINTER, ...]
// and exits 0 when there are no more errors than MAX_ERRORS (default 0), 1 otherwise.
// node validate.js --each FILE...: the same line for every FILE, one after the other in
// one process (Node.js starts once, not once a file); exits 1 when any has an error.
'use strict';
const fs = require('fs');
const path = require('path');
const validator = require('gltf-validator');

// The line for `file` and its number of errors (-1 when the validator failed).
function validate(file) {
  const folder = path.dirname(file);
  return Promise.resolve()
    .then(() => validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
      uri: path.basename(file),
      maxIssues: 100,
      externalResourceFunction: (uri) =>
        new Promise((resolve, reject) => {
          fs.readFile(path.join(folder, decodeURIComponent(uri)), (err, data) =>
            err ? reject(err.toString()) : resolve(new Uint8Array(data)));
        }),
    }))
    .then((report) => {
      const i = report.issues;
      const errors = i.messages.filter((m) => m.severity === 0);
      const detail = errors.map((m) => `${m.code} at ${m.pointer || '-'}`).join(', ');
      return {
        line: `${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos` +
              (detail ? `: ${detail}` : ''),
        errors: i.numErrors,
      };
    })
    .catch((e) => ({line: `${file}: validator failed: ${e}`, errors: -1}));
}

async function main() {
  if (process.argv[2] === '--each') {
    let status = 0;
    for (const file of process.argv.slice(3)) {
      const r = await validate(file);
      console.log(r.line);
      if (r.errors !== 0) status = 1;
    }
    process.exit(status);
  }
  const maxErrors = Number(process.argv[3] || 0);
  const r = await validate(process.argv[2]);
  console.log(r.line);
  process.exit(r.errors < 0 ? 2 : r.errors > maxErrors ? 1 : 0);
}
main();
