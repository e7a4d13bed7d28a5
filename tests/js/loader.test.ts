// Loading the .wasm: a source that cannot be used (a wrong path or URL, an HTTP error, an HTML
// page instead of the file, corrupt bytes, a wrong option type) gives a LieshapeError that names
// where it looked and what to do; a good file served with any Content-Type loads.
import { readFileSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { runInNewContext } from 'node:vm';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

import { compileWasm, createDistancePool, createLieshape, defaultWasmUrl, LieshapeError } from '../../dist/index.js';
import { tempDir } from './helpers.js';

const wasmBytes = readFileSync(defaultWasmUrl());
let server: Server;
let base: string;

beforeAll(async () => {
  server = createServer((req, res) => {
    if (req.url === '/lieshape.wasm') res.writeHead(200, { 'content-type': 'application/wasm' }).end(wasmBytes);
    else if (req.url === '/octet/lieshape.wasm') res.writeHead(200, { 'content-type': 'application/octet-stream' }).end(wasmBytes);
    else if (req.url === '/spa/lieshape.wasm') res.writeHead(200, { 'content-type': 'text/html' }).end('<!doctype html><html><body>app</body></html>');
    else if (req.url === '/corrupt.wasm') res.writeHead(200, { 'content-type': 'application/wasm' }).end(Buffer.from([0, 0x61, 0x73, 0x6d, 9, 9, 9, 9]));
    else res.writeHead(404, 'Not Found').end('not found');
  });
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  base = `http://127.0.0.1:${(server.address() as AddressInfo).port}`;
});
afterAll(() => new Promise<void>((resolve) => server.close(() => resolve())));

async function loadError(f: () => Promise<unknown>, kind: string, ...messages: (string | RegExp)[]): Promise<LieshapeError> {
  let caught: unknown;
  try {
    await f();
  } catch (e) {
    caught = e;
  }
  expect(caught).toBeInstanceOf(LieshapeError);
  const e = caught as LieshapeError;
  expect(e.kind).toBe(kind);
  for (const m of messages) expect(e.message).toMatch(m);
  return e;
}

describe('wasm sources that cannot be loaded', () => {
  it('a file path that does not exist names the path and the wasmUrl option', async () => {
    const { dir, cleanup } = tempDir();
    try {
      const missing = join(dir, 'nope', 'lieshape.wasm');
      await loadError(() => createLieshape({ wasmUrl: missing }), 'LoadError', missing, /no such file/, /Check the wasmUrl option/);
      await loadError(() => createLieshape({ wasmUrl: pathToFileURL(missing) }), 'LoadError', missing);
      // a relative path is taken from the current directory, as fs does (not from the package's folder)
      await loadError(() => createLieshape({ wasmUrl: 'vendor/lieshape.wasm' }), 'LoadError', join(process.cwd(), 'vendor', 'lieshape.wasm'));
      await loadError(() => createDistancePool({ wasmUrl: missing, size: 1 }), 'LoadError', missing);
    } finally {
      cleanup();
    }
  });

  it('HTTP errors, an HTML page and corrupt bytes name the URL and the problem', async () => {
    await loadError(() => createLieshape({ wasmUrl: `${base}/missing/lieshape.wasm` }), 'LoadError', `${base}/missing/lieshape.wasm`, /HTTP 404 Not Found/);
    await loadError(() => createLieshape({ wasmUrl: `${base}/spa/lieshape.wasm` }), 'LoadError', `${base}/spa/lieshape.wasm`, /text \(HTML\?\), not WebAssembly: it starts with '<!doctype html>/);
    await loadError(() => createLieshape({ wasmUrl: `${base}/corrupt.wasm` }), 'LoadError', `${base}/corrupt.wasm`, /not a WebAssembly module \(CompileError/);
    await loadError(() => createLieshape({ wasmUrl: 'http://127.0.0.1:1/lieshape.wasm' }), 'LoadError', 'http://127.0.0.1:1/lieshape.wasm', /the request failed/);
  });

  it('bad wasmBinary / wasmModule / wasmUrl values say what is expected', async () => {
    await loadError(() => createLieshape({ wasmBinary: new Uint8Array([1, 2, 3, 4]) }), 'LoadError', /from wasmBinary: it is not a WebAssembly module/);
    await loadError(() => createLieshape({ wasmBinary: new Uint8Array(0) }), 'LoadError', /the file is empty/);
    await loadError(() => createLieshape({ wasmBinary: 'lieshape.wasm' as never }), 'InvalidArgument', /wasmBinary must be the bytes of lieshape\.wasm \(an ArrayBuffer or a Uint8Array\), got the string 'lieshape\.wasm'$/);
    await loadError(() => createLieshape({ wasmModule: {} as never }), 'InvalidArgument', /wasmModule must be a WebAssembly\.Module/);
    await loadError(() => createLieshape({ wasmUrl: 42 as never }), 'InvalidArgument', /wasmUrl must be the URL or file path of lieshape\.wasm \(a string or a URL\), got 42$/);
    await loadError(() => createLieshape({ wasmUrl: '' }), 'InvalidArgument', /got an empty string/);
    await loadError(() => compileWasm({ wasmUrl: 42 as never }), 'InvalidArgument', /wasmUrl must be/);
  });

  it('a module of another build is refused at instantiation with advice', async () => {
    // a valid module that imports env.nope, which lieshape's glue does not provide (its import module has another name)
    const foreign = new Uint8Array([0, 0x61, 0x73, 0x6d, 1, 0, 0, 0, 1, 4, 1, 0x60, 0, 0, 2, 12, 1, 3, 0x65, 0x6e, 0x76, 4, 0x6e, 0x6f, 0x70, 0x65, 0, 0]);
    await loadError(() => createLieshape({ wasmBinary: foreign }), 'LoadError', /does not fit this version of the package's JavaScript \((LinkError|TypeError)/);
  });
});

describe('wasm sources that load', () => {
  it('bytes and a compiled module from another realm (a vm context, an iframe) are accepted', async () => {
    const bytes = runInNewContext('Uint8Array.from(b)', { b: wasmBytes }) as Uint8Array;
    expect(bytes instanceof Uint8Array).toBe(false);
    const fromBytes = await createLieshape({ wasmBinary: bytes });
    expect(fromBytes.so3Exp([0, 0, 0])[0]).toBe(1);
    fromBytes.dispose();
    const module = runInNewContext('new WebAssembly.Module(b)', { b: wasmBytes }) as WebAssembly.Module;
    expect(module instanceof WebAssembly.Module).toBe(false);
    const fromModule = await createLieshape({ wasmModule: module });
    expect(fromModule.so3Exp([0, 0, 0])[0]).toBe(1);
    fromModule.dispose();
  });

  it('over HTTP with application/wasm and with another Content-Type; the module works after the failures above', async () => {
    for (const path of ['/lieshape.wasm', '/octet/lieshape.wasm']) {
      const ls = await createLieshape({ wasmUrl: `${base}${path}` });
      expect(ls.so3Exp([0, 0, 0])[0]).toBe(1);
      ls.dispose();
    }
    const ls = await createLieshape();
    expect(ls.so3Exp([0, 0, 0])[8]).toBe(1);
    ls.dispose();
  });
});
