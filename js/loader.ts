/**
 * Loading the wasm module in browsers, Web Workers and Node. The .wasm file is compiled once per
 * JS realm and cached; every {@link createLieshape} call instantiates it afresh (its own heap).
 * @module
 */
import createLieshapeModule from './wasm/lieshape.mjs';
import type { RawModule } from './raw.js';
import { checkOptions } from './options.js';

/**
 * A compiled `WebAssembly.Module`. Spelled structurally so that these types check in a Node
 * project without lib DOM (where `WebAssembly` is not declared; then it is `object`).
 */
export type CompiledWasm = typeof globalThis extends { WebAssembly: { Module: abstract new (...args: never[]) => infer M } } ? M : object;

/** Where the compiled wasm comes from. */
export interface WasmSource {
  /** A compiled module (e.g. received from another thread). Takes precedence. */
  wasmModule?: CompiledWasm;
  /** The .wasm bytes. */
  wasmBinary?: ArrayBuffer | Uint8Array;
  /** URL of lieshape.wasm; default: next to this file (dist/wasm/lieshape.wasm). */
  wasmUrl?: string | URL;
}

/** True under Node.js (also in worker_threads). @internal */
export const isNode: boolean =
  typeof process === 'object' && process !== null && typeof process.versions === 'object' && typeof process.versions.node === 'string';

/** The default location; a literal `new URL(..., import.meta.url)` so bundlers (Vite) ship the file. */
export function defaultWasmUrl(): URL {
  return new URL('./wasm/lieshape.wasm', import.meta.url);
}

// Hidden from bundlers: this import only ever runs under Node.
const nodeFs = 'node:fs/promises';

async function readBytes(url: URL): Promise<ArrayBuffer | Uint8Array> {
  if (isNode && url.protocol === 'file:') {
    const fs = (await import(/* webpackIgnore: true */ /* @vite-ignore */ nodeFs)) as typeof import('node:fs/promises');
    return fs.readFile(url);
  }
  const response = await fetch(url);
  if (!response.ok) throw new Error(`lieshape: cannot load ${url.href}: HTTP ${response.status}`);
  return response.arrayBuffer();
}

let defaultModule: Promise<WebAssembly.Module> | undefined;

/** Compiles the wasm (cached for the default URL). */
export async function compileWasm(source: WasmSource = {}): Promise<CompiledWasm> {
  checkOptions(source, ['wasmModule', 'wasmBinary', 'wasmUrl'] satisfies (keyof WasmSource)[], 'compileWasm option');
  if (source.wasmModule) return source.wasmModule;
  if (source.wasmBinary) return WebAssembly.compile(source.wasmBinary as BufferSource);
  if (source.wasmUrl !== undefined) return compileFromUrl(new URL(String(source.wasmUrl), defaultWasmUrl()));
  defaultModule ??= compileFromUrl(defaultWasmUrl()).catch((e: unknown) => {
    defaultModule = undefined;
    throw e;
  });
  return defaultModule;
}

async function compileFromUrl(url: URL): Promise<WebAssembly.Module> {
  if (!(isNode && url.protocol === 'file:') && typeof WebAssembly.compileStreaming === 'function') {
    try {
      return await WebAssembly.compileStreaming(fetch(url));
    } catch {
      // e.g. a server that does not send application/wasm: fall back to bytes
    }
  }
  return WebAssembly.compile((await readBytes(url)) as BufferSource);
}

/** Instantiates the raw embind module. @internal */
export async function instantiateRaw(source: WasmSource = {}): Promise<RawModule> {
  const wasmModule = (await compileWasm(source)) as WebAssembly.Module;
  let fail!: (e: unknown) => void;
  const failed = new Promise<never>((_, reject) => (fail = reject));
  const raw = createLieshapeModule({
    instantiateWasm(imports, receiveInstance) {
      WebAssembly.instantiate(wasmModule, imports).then((instance) => receiveInstance(instance, wasmModule), fail);
      return {};
    },
    print: () => {},
    printErr: (text) => console.warn(`lieshape: ${text}`),
    onAbort: (what) => fail(new Error(`lieshape: wasm aborted: ${String(what)}`)),
  });
  return (await Promise.race([raw, failed])) as RawModule;
}
