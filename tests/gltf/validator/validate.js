// Runs the Khronos glTF validator (npm gltf-validator, pinned in package.json, installed by
// ./setup.sh with `npm ci`) on each file given: prints a summary line per file and every error
// and warning, and exits 1 when a file has an error (2 when a file cannot be read).
//   node validate.js FILE.glb|FILE.gltf ...
'use strict';
const fs = require('fs');
const path = require('path');
const validator = require('gltf-validator');

async function validate(file) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0,
    // A .gltf names its .bin relative to itself.
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        fs.readFile(path.join(path.dirname(file), decodeURIComponent(uri)), (err, data) =>
          err ? reject(err.toString()) : resolve(new Uint8Array(data)));
      }),
  });
  const issues = report.issues;
  console.log(`${file}: errors ${issues.numErrors}, warnings ${issues.numWarnings}, ` +
              `infos ${issues.numInfos}, hints ${issues.numHints}`);
  for (const m of issues.messages)
    if (m.severity <= 1) console.log(`  ${m.severity === 0 ? 'error' : 'warning'} ${m.code} at ${m.pointer}: ${m.message}`);
  return issues.numErrors;
}

(async () => {
  const files = process.argv.slice(2);
  if (files.length === 0) {
    console.error('usage: node validate.js FILE.glb|FILE.gltf ...');
    process.exit(2);
  }
  let errors = 0;
  for (const file of files) {
    try {
      errors += await validate(file);
    } catch (e) {
      console.error(`${file}: cannot validate: ${e}`);
      process.exit(2);
    }
  }
  process.exit(errors > 0 ? 1 : 0);
})();
