// The simulation's speed in WebAssembly, without a browser (docs/performance/speed.md):
//   cargo build -p linesail-core --example wasm_speed --target wasm32-unknown-unknown --profile wasm-worker
//   node tests/web/wasm_speed.mjs target/wasm32-unknown-unknown/wasm-worker/examples/wasm_speed.wasm
// runs its four cases once to warm up, then times rounds of them and prints
// each round's milliseconds and the best.
import { instantiate } from './wasm_module.mjs';

const { exports, args: [roundsArg] } = instantiate('node tests/web/wasm_speed.mjs MODULE.wasm [ROUNDS]');
const sum = exports.run_cases(1);
if (!Number.isFinite(sum)) throw new Error(`a case failed: ${sum}`);
const rounds = Number(roundsArg ?? 5);
const ms = [];
for (let r = 0; r < rounds; r++) {
  const t0 = performance.now();
  exports.run_cases(1);
  ms.push(performance.now() - t0);
}
console.log(JSON.stringify({ sum, round_ms: ms.map((m) => Math.round(m * 10) / 10), best_ms: Math.round(Math.min(...ms) * 10) / 10 }));
