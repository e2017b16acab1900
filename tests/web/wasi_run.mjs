#!/usr/bin/env node
// Cargo's runner for wasm32-wasip1 (.cargo/config.toml): runs a WebAssembly test binary
// under node's WASI with the arguments cargo gives it and exits with its status, so that
// `cargo test -p linesail-core --target wasm32-wasip1` runs the simulation core's unit
// tests on the web build's SIMD128 passes.
import { readFileSync } from 'node:fs';
import { WASI } from 'node:wasi';

const [path, ...args] = process.argv.slice(2);
if (!path) {
  console.error('usage: node tests/web/wasi_run.mjs MODULE.wasm [ARGS...]');
  process.exit(2);
}
const wasi = new WASI({ version: 'preview1', args: [path, ...args], env: process.env, returnOnExit: true });
const module = await WebAssembly.compile(readFileSync(path));
const instance = await WebAssembly.instantiate(module, wasi.getImportObject());
process.exit(wasi.start(instance));
