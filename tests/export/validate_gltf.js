// Runs the Khronos glTF validator (npm package gltf-validator) on one file.
//   node validate_gltf.js <folder holding node_modules/gltf-validator> <file.gltf|file.glb>
// Prints the validator's issue summary and every message as JSON on stdout;
// exits 0 when it reports no errors, 1 when it reports errors, 2 when it cannot run.
'use strict';
const fs = require('fs');
const path = require('path');

const [prefix, file] = process.argv.slice(2);
if (!prefix || !file) {
  console.error('usage: node validate_gltf.js <npm prefix> <file.gltf|file.glb>');
  process.exit(2);
}
let validator;
try {
  validator = require(path.join(path.resolve(prefix), 'node_modules', 'gltf-validator'));
} catch (e) {
  console.error(`gltf-validator is not installed under ${prefix}/node_modules (bash cmake/setup.sh test installs it): ${e.message}`);
  process.exit(2);
}
const folder = path.dirname(path.resolve(file));
validator
  .validateBytes(new Uint8Array(fs.readFileSync(file)), {
    uri: path.basename(file),
    maxIssues: 0,
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        fs.readFile(path.join(folder, decodeURIComponent(uri)), (err, data) =>
          err ? reject(err.toString()) : resolve(new Uint8Array(data)));
      }),
  })
  .then((report) => {
    const issues = report.issues;
    console.log(JSON.stringify({
      numErrors: issues.numErrors, numWarnings: issues.numWarnings, numInfos: issues.numInfos,
      numHints: issues.numHints, messages: issues.messages,
    }, null, 1));
    process.exit(issues.numErrors > 0 ? 1 : 0);
  })
  .catch((e) => {
    console.error(`the validator failed on ${file}: ${e}`);
    process.exit(2);
  });
