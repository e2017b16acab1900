// The web build's bits guard (docs/speed.md), the web's tests/bits.rs:
//   cargo build -p linesail-core --example wasm_speed --target wasm32-unknown-unknown --profile wasm-release
//   node tests/web/wasm_bits.mjs target/wasm32-unknown-unknown/wasm-release/examples/wasm_speed.wasm
// runs the bits guard's runs (every built-in case under every named option) in the module
// and compares each run's digest with tests/regression/bits_wasm.json, recorded by the web
// build before its SIMD128 passes (`--record` re-records it). Exits 1 naming every run
// that differs. It also says how many runs give the native build's bits
// (tests/regression/bits.json): the runs at altitude do not, because WebAssembly has no
// math library of its own and Rust's (libm) rounds some of exp, ln and powf otherwise
// than the native one.
import { readFileSync, writeFileSync } from 'node:fs';

const [path, flag] = process.argv.slice(2);
if (!path) {
  console.error('usage: node tests/web/wasm_bits.mjs MODULE.wasm');
  process.exit(2);
}
const module = new WebAssembly.Module(readFileSync(path));
const imports = {};
for (const { module: from, name } of WebAssembly.Module.imports(module)) {
  imports[from] ??= {};
  imports[from][name] = () => {
    throw new Error(`${from}.${name} called`);
  };
}
const { exports } = new WebAssembly.Instance(module, imports);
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
