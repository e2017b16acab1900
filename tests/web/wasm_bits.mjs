// The web build's bits guard (docs/performance/speed.md), the web's tests/core/bits.rs:
//   cargo build -p linesail-core --example wasm_speed --target wasm32-unknown-unknown --profile wasm-worker
//   node tests/web/wasm_bits.mjs target/wasm32-unknown-unknown/wasm-worker/examples/wasm_speed.wasm
// runs the bits guard's runs (every built-in case under every named option) in the module
// and compares each run's digest with tests/regression/bits_wasm.json, recorded by the web
// build before its SIMD128 passes (`--record` re-records it). Exits 1 naming every run
// that differs. It also says how many runs give the native build's bits
// (tests/regression/bits.json): only the ground test's do, because in every other run some
// recorded zigzag angle differs: its atan2 comes from Rust's libm in WebAssembly (which has no math
// library of its own) and from the C library natively, and the two round some angles one
// ulp apart (at most 4e-16 relative; every other figure of the six built-in runs compared
// whole is the native build's, bit for bit: docs/performance/speed.md).
import { readFileSync, writeFileSync } from 'node:fs';
import { instantiate } from './wasm_module.mjs';

const { exports, args: [flag] } = instantiate('node tests/web/wasm_bits.mjs MODULE.wasm [--record]');
const at = exports.bits_json();
const bytes = new Uint8Array(exports.memory.buffer, at, exports.bits_json_len());
const now = JSON.parse(new TextDecoder().decode(bytes));
const file = (name) => new URL(`../regression/${name}`, import.meta.url);
if (flag === '--record') {
  writeFileSync(file('bits_wasm.json'), JSON.stringify(now, Object.keys(now).sort(), 2) + '\n');
  console.log(`recorded ${Object.keys(now).length} runs in tests/regression/bits_wasm.json`);
  process.exit(0);
}
const native = JSON.parse(readFileSync(file('bits.json')));
const same = Object.keys(native).filter((n) => now[n] === native[n]).length;
const recorded = JSON.parse(readFileSync(file('bits_wasm.json')));
const names = new Set([...Object.keys(recorded), ...Object.keys(now)]);
const differ = [...names].filter((n) => now[n] !== recorded[n]);
if (differ.length > 0) {
  console.error(`${differ.length} of ${names.size} runs differ from the web's recorded bits: ${differ.join(', ')}`);
  process.exit(1);
}
console.log(`${names.size} runs give the web's recorded bits (${same} of them the native build's too)`);
