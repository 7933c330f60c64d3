#!/usr/bin/env node
// Validates glTF files with the Khronos glTF-Validator and prints one line per file:
//   <path>: errors=N warnings=N infos=N [first error codes]
// Exit status: 0 when every file has 0 errors, 1 otherwise, 2 on bad usage.
'use strict';
const fs = require('fs');
const path = require('path');
const validator = require('gltf-validator');

async function validateOne(file) {
  const data = new Uint8Array(fs.readFileSync(file));
  const dir = path.dirname(file);
  const report = await validator.validateBytes(data, {
    uri: path.basename(file),
    maxIssues: 1000,
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        fs.readFile(path.join(dir, decodeURIComponent(uri)), (err, bytes) =>
          err ? reject(err.toString()) : resolve(new Uint8Array(bytes)));
      }),
  });
  const issues = report.issues;
  const codes = issues.messages.filter((m) => m.severity === 0).slice(0, 5)
    .map((m) => `${m.code} ${m.pointer || ''}`.trim());
  console.log(`${file}: errors=${issues.numErrors} warnings=${issues.numWarnings} infos=${issues.numInfos}` +
              (codes.length ? ` [${codes.join('; ')}]` : ''));
  return issues.numErrors;
}

(async () => {
  const files = process.argv.slice(2);
  if (files.length === 0) {
    console.error('usage: validate.js FILE.glb [FILE.gltf ...]');
    process.exit(2);
  }
  let failed = 0;
  for (const f of files) {
    try {
      if ((await validateOne(f)) > 0) failed++;
    } catch (e) {
      console.log(`${f}: errors=1 [cannot validate: ${e}]`);
      failed++;
    }
  }
  process.exit(failed ? 1 : 0);
})();
