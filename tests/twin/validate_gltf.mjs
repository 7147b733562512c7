// Prints the Khronos glTF validator's report of one GLB file as JSON (tests/twin/test_gltf.py).
import { readFileSync } from "node:fs";
import validator from "gltf-validator";

const path = process.argv[2];
const report = await validator.validateBytes(new Uint8Array(readFileSync(path)), { uri: path, maxIssues: 100 });
console.log(JSON.stringify(report));
