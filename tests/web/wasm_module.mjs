// The simulation's WebAssembly module (crates/linesail-core/examples/wasm_speed.rs) for
// the node scripts beside this one: the module at the path given first on the command
// line, instantiated, and the rest of the arguments. Its wasm-bindgen imports are never
// called by the simulation; they are stubbed to throw if they are.
import { readFileSync } from 'node:fs';

export function instantiate(usage) {
  const [path, ...rest] = process.argv.slice(2);
  if (!path) {
    console.error(`usage: ${usage}`);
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
  return { exports: new WebAssembly.Instance(module, imports).exports, args: rest };
}
