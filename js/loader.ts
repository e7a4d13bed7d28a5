/**
 * Loading the wasm module in browsers, Web Workers and Node. The .wasm file is compiled once per
 * JS realm and cached; every {@link createLieshape} call instantiates it afresh (its own heap).
 * @module
 */
import createLieshapeModule from './wasm/lieshape.mjs';
import type { RawModule } from './raw.js';
import { checkOptions } from './options.js';
import { describeValue, invalid, LieshapeError } from './errors.js';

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
  /**
   * Where lieshape.wasm is; default: next to this file (dist/wasm/lieshape.wasm). A URL, or under
   * Node also a file path. A relative one is resolved as `fetch` does, against the page (browsers)
   * or, under Node, against the current directory.
   */
  wasmUrl?: string | URL;
}

/** True under Node.js (also in worker_threads). @internal */
export const isNode: boolean =
  typeof process === 'object' && process !== null && typeof process.versions === 'object' && typeof process.versions.node === 'string';

/** The default location; a literal `new URL(..., import.meta.url)` so bundlers (Vite) ship the file. */
export function defaultWasmUrl(): URL {
  return new URL('./wasm/lieshape.wasm', import.meta.url);
}

// Hidden from bundlers: these imports only ever run under Node.
const nodeFs = 'node:fs/promises';
const nodeUrl = 'node:url';

const nodeUrlModule = () => import(/* webpackIgnore: true */ /* @vite-ignore */ nodeUrl) as Promise<typeof import('node:url')>;

/** A URL scheme of two or more letters (so that a Windows path `C:\...` is not taken for one). */
const HAS_SCHEME = /^[a-z][a-z\d+.-]+:/i;

/**
 * A URL option (`wasmUrl`, the pool's `workerUrl`) as a URL: a URL, or under Node a file path
 * (relative to the current directory); a relative URL is resolved against the page, as fetch
 * does. `what` describes the file, for the error. @internal
 */
export async function resolveUrlOption(value: unknown, name: string, what: string): Promise<URL> {
  if (value instanceof URL) return value;
  if (typeof value !== 'string' || value.trim() === '')
    invalid(`${name} must be the URL or file path of ${what} (a string or a URL), got ${describeValue(value)}`);
  if (isNode && !HAS_SCHEME.test(value)) return (await nodeUrlModule()).pathToFileURL(value);
  const g = globalThis as { document?: { baseURI?: string }; location?: { href?: string } };
  const base = g.document?.baseURI ?? g.location?.href;
  try {
    return base !== undefined ? new URL(value, base) : new URL(value);
  } catch {
    return invalid(`${name} '${value}' is not a valid URL`);
  }
}

/** How an error names `url`: a file path for file: URLs under Node, else the URL. @internal */
export async function describeUrl(url: URL): Promise<string> {
  if (isNode && url.protocol === 'file:') {
    try {
      return (await nodeUrlModule()).fileURLToPath(url);
    } catch {
      // not a local path: fall through
    }
  }
  return url.href;
}

/** What the user can do when the .wasm at `url` cannot be used; `given`: the URL came from wasmUrl. */
function loadHint(given: boolean): string {
  return given
    ? 'Check the wasmUrl option: it must point to a copy of node_modules/lieshape/dist/wasm/lieshape.wasm (or pass wasmBinary / wasmModule)'
    : 'The package\'s dist/wasm/lieshape.wasm is missing there (a bundler that did not copy it?): copy node_modules/lieshape/dist/wasm/lieshape.wasm to that place, or to another and pass its URL (or, in Node, path) as wasmUrl (README, "Bundler notes")';
}

function loadError(where: string, problem: string, hint: string): LieshapeError {
  return new LieshapeError('LoadError', `lieshape: cannot load the WebAssembly module from ${where}: ${problem}. ${hint}`);
}

/** Why `bytes` did not compile, in words: an HTML page instead of the file, or other bytes. */
function compileProblem(bytes: ArrayBuffer | ArrayBufferView, e: unknown): string {
  const view = ArrayBuffer.isView(bytes) ? new Uint8Array(bytes.buffer, bytes.byteOffset, bytes.byteLength) : new Uint8Array(bytes);
  const head = String.fromCharCode(...view.subarray(0, 64)).trimStart();
  const detail = e instanceof Error ? `${e.name}: ${e.message}` : String(e);
  if (view.length === 0) return 'the file is empty';
  if (head.startsWith('<')) return `it is text (HTML?), not WebAssembly: it starts with '${head.slice(0, 20).replace(/\s+/g, ' ')}' (a page a server sends for a missing file?) (${detail})`;
  return `it is not a WebAssembly module (${detail})`;
}

function errorText(e: unknown): string {
  if (!(e instanceof Error)) return String(e);
  const code = (e as { code?: unknown }).code;
  const cause = e.cause instanceof Error ? `: ${e.cause.message}` : '';
  if (code === 'ENOENT') return 'no such file';
  return `${e.message}${cause}`;
}

async function compileBytes(bytes: ArrayBuffer | ArrayBufferView, where: string, hint: string): Promise<WebAssembly.Module> {
  try {
    return await WebAssembly.compile(bytes as BufferSource);
  } catch (e) {
    throw loadError(where, compileProblem(bytes, e), hint);
  }
}

let defaultModule: Promise<WebAssembly.Module> | undefined;

/** Compiles the wasm (cached for the default URL). Load failures are a LieshapeError of kind 'LoadError' naming the URL. */
export async function compileWasm(source: WasmSource = {}): Promise<CompiledWasm> {
  checkOptions(source, ['wasmModule', 'wasmBinary', 'wasmUrl'] satisfies (keyof WasmSource)[], 'compileWasm option');
  if (source.wasmModule !== undefined) {
    // By its tag, not instanceof: a module from another realm (an iframe, a vm context) is one too.
    if (Object.prototype.toString.call(source.wasmModule) !== '[object WebAssembly.Module]')
      invalid(`wasmModule must be a WebAssembly.Module (from compileWasm()), got ${describeValue(source.wasmModule)}`);
    return source.wasmModule;
  }
  if (source.wasmBinary !== undefined) {
    const b: unknown = source.wasmBinary;
    if (!(ArrayBuffer.isView(b) || Object.prototype.toString.call(b) === '[object ArrayBuffer]'))
      invalid(`wasmBinary must be the bytes of lieshape.wasm (an ArrayBuffer or a Uint8Array), got ${describeValue(b)}`);
    return compileBytes(b as ArrayBuffer | ArrayBufferView, 'wasmBinary', 'Pass the bytes of node_modules/lieshape/dist/wasm/lieshape.wasm');
  }
  if (source.wasmUrl !== undefined) return compileFromUrl(await resolveUrlOption(source.wasmUrl, 'wasmUrl', 'lieshape.wasm'), true);
  defaultModule ??= compileFromUrl(defaultWasmUrl(), false).catch((e: unknown) => {
    defaultModule = undefined;
    throw e;
  });
  return defaultModule;
}

async function compileFromUrl(url: URL, given: boolean): Promise<WebAssembly.Module> {
  const where = await describeUrl(url);
  const hint = loadHint(given);
  if (isNode && url.protocol === 'file:') {
    const fs = (await import(/* webpackIgnore: true */ /* @vite-ignore */ nodeFs)) as typeof import('node:fs/promises');
    let bytes: Uint8Array;
    try {
      bytes = await fs.readFile(url);
    } catch (e) {
      throw loadError(where, errorText(e), hint);
    }
    return compileBytes(bytes, where, hint);
  }
  let response: Response;
  try {
    response = await fetch(url);
  } catch (e) {
    throw loadError(where, `the request failed (${errorText(e)})`, hint);
  }
  if (!response.ok) throw loadError(where, `HTTP ${response.status}${response.statusText ? ` ${response.statusText}` : ''}`, hint);
  const type = response.headers.get('content-type') ?? '';
  if (typeof WebAssembly.compileStreaming === 'function' && type.split(';')[0]!.trim() === 'application/wasm') {
    try {
      return await WebAssembly.compileStreaming(response.clone());
    } catch {
      // compiled again from the bytes below, whose error says what is wrong
    }
  }
  // Any other Content-Type (a server that does not know .wasm) works too, from the bytes.
  let bytes: ArrayBuffer;
  try {
    bytes = await response.arrayBuffer();
  } catch (e) {
    throw loadError(where, `reading the response failed (${errorText(e)})`, hint);
  }
  return compileBytes(bytes, where, hint);
}

/** Instantiates the raw embind module. @internal */
export async function instantiateRaw(source: WasmSource = {}): Promise<RawModule> {
  const wasmModule = (await compileWasm(source)) as WebAssembly.Module;
  let fail!: (e: unknown) => void;
  const failed = new Promise<never>((_, reject) => (fail = reject));
  const raw = createLieshapeModule({
    instantiateWasm(imports, receiveInstance) {
      WebAssembly.instantiate(wasmModule, imports).then(
        (instance) => receiveInstance(instance, wasmModule),
        (e: unknown) =>
          fail(
            new LieshapeError(
              'LoadError',
              `lieshape: the WebAssembly module does not fit this version of the package's JavaScript (${e instanceof Error ? `${e.name}: ${e.message}` : String(e)}). Use the lieshape.wasm of the same lieshape version (node_modules/lieshape/dist/wasm/lieshape.wasm), or a module from its compileWasm()`,
            ),
          ),
      );
      return {};
    },
    print: () => {},
    printErr: (text) => console.warn(`lieshape: ${text}`),
    onAbort: (what) => fail(new LieshapeError('LoadError', `lieshape: wasm aborted while starting: ${String(what)}`)),
  });
  return (await Promise.race([raw, failed])) as RawModule;
}
