// Validates a .glb with the Khronos glTF-Validator and prints its report's issue counts as JSON on one line.
// usage: node validate-gltf.js VALIDATOR_DIR FILE.glb
const path = require('path');
const fs = require('fs');
const validator = require(path.resolve(process.argv[2], 'node_modules', 'gltf-validator'));
const file = process.argv[3];
validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {maxIssues: 0})
    .then(report => {
        const i = report.issues;
        const errors = i.messages.filter(m => m.severity === 0).map(m => m.code + ' ' + m.pointer + ': ' + m.message);
        console.log(JSON.stringify({errors: i.numErrors, warnings: i.numWarnings, infos: i.numInfos, first: errors.slice(0, 5),
            warningCodes: [...new Set(i.messages.filter(m => m.severity === 1).map(m => m.code))]}));
    })
    .catch(e => { console.error('validator failed: ' + e); process.exit(2); });
