#!/usr/bin/env node
// Validates glTF / GLB files with Khronos' glTF-Validator (npm package gltf-validator, installed into
// scripts/node_modules by scripts/setup.sh).
//
//   node scripts/gltf_validate.js [--strict] [--verbose] FILE...
//
// Prints a summary line per file and every error and warning (--verbose: infos and hints too).
// Exit status: 0 valid, 1 errors (or, with --strict, warnings), 2 bad usage or unreadable file,
// 3 the validator package is not installed.
'use strict';
const fs = require('fs');
const path = require('path');

let validator;
try {
  validator = require(path.join(__dirname, 'node_modules', 'gltf-validator'));
} catch (e) {
  console.error('gltf_validate: the gltf-validator package is missing; run scripts/setup.sh ' +
                '(npm install --prefix scripts)');
  process.exit(3);
}

const args = process.argv.slice(2);
const strict = args.includes('--strict');
const verbose = args.includes('--verbose');
const files = args.filter((a) => !a.startsWith('--'));
if (files.length === 0) {
  console.error('usage: node scripts/gltf_validate.js [--strict] [--verbose] FILE...');
  process.exit(2);
}

const severityName = ['error', 'warning', 'info', 'hint'];

async function validate(file) {
  let bytes;
  try {
    bytes = fs.readFileSync(file);
  } catch (e) {
    console.error(`${file}: cannot read: ${e.message}`);
    return 2;
  }
  const report = await validator.validateBytes(new Uint8Array(bytes), {
    uri: path.basename(file),
    maxIssues: 0,  // report every issue
    // Porter writes self-contained GLB files: any external reference is a bug.
    externalResourceFunction: (uri) => Promise.reject(`external resource not allowed: ${uri}`),
  });
  const is = report.issues;
  console.log(`${file}: ${is.numErrors} errors, ${is.numWarnings} warnings, ${is.numInfos} infos, ` +
              `${is.numHints} hints`);
  for (const m of is.messages) {
    if (m.severity <= 1 || verbose)
      console.log(`  ${severityName[m.severity]} ${m.code} at ${m.pointer || m.offset || ''}: ${m.message}`);
  }
  return is.numErrors > 0 || (strict && is.numWarnings > 0) ? 1 : 0;
}

(async () => {
  let status = 0;
  for (const f of files) {
    try {
      status = Math.max(status, await validate(f));
    } catch (e) {
      console.error(`${f}: validator failed: ${e}`);
      status = Math.max(status, 1);
    }
  }
  process.exit(status);
})();
