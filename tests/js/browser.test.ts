// The package in a real browser (headless Chromium via playwright-core): the ES module loads and
// fetches its .wasm, aligns, reports errors as Errors and stays usable, runs inside a module Web
// Worker, and its worker pool (Web Workers) returns the same matrix as Node's single-threaded one.
import { existsSync, readFileSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { extname, join, normalize } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

import { createLieshape, type Curve } from '../../dist/index.js';
import { repoRoot, smoothSo3Curve } from './helpers.js';

const chromium = process.env.LIESHAPE_CHROMIUM ?? '/usr/bin/chromium';
const TYPES: Record<string, string> = { '.js': 'text/javascript', '.mjs': 'text/javascript', '.wasm': 'application/wasm', '.html': 'text/html' };

let server: Server;
let base: string;
let browser: import('playwright-core').Browser;

beforeAll(async () => {
  if (!existsSync(chromium)) throw new Error(`Chromium not found at ${chromium} (scripts/setup.sh installs it; or set LIESHAPE_CHROMIUM)`);
  server = createServer((req, res) => {
    const path = normalize(decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname));
    const file = join(repoRoot, path);
    if (path === '/' ) {
      res.writeHead(200, { 'content-type': 'text/html' }).end('<!doctype html><title>lieshape</title>');
      return;
    }
    if (!file.startsWith(join(repoRoot, 'dist')) || !existsSync(file)) {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream' }).end(readFileSync(file));
  });
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  base = `http://127.0.0.1:${(server.address() as AddressInfo).port}`;
  const { chromium: launcher } = await import('playwright-core');
  browser = await launcher.launch({
    executablePath: chromium,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
});
afterAll(async () => {
  await browser?.close();
  await new Promise((resolve) => server?.close(resolve));
});

function plain(c: Curve) {
  return { ...c, grid: Array.from(c.grid), rotations: Array.from(c.rotations), translations: null };
}

describe('in Chromium', () => {
  it('main thread, module worker and worker pool give the numbers Node gives', async () => {
    const ls = await createLieshape();
    const curves = [1, 2, 3, 4].map((s) => smoothSo3Curve(ls, 40, 3, s));
    const expected = { distance: ls.align(curves[0]!, curves[1]!).distance, matrix: Array.from(ls.distanceMatrix(curves, { depth: 5 })) };

    const page = await browser.newPage();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.goto(base + '/');
    // A string, not a function: the test file is transformed by Vitest, the page code must not be.
    const script = `(async () => {
      const base = ${JSON.stringify(base)};
      const curves = ${JSON.stringify(curves.map(plain))}.map((c) => ({ ...c, grid: new Float64Array(c.grid), rotations: new Float64Array(c.rotations) }));
      const mod = await import(base + '/dist/index.js');
      const ls = await mod.createLieshape();
      const distance = ls.align(curves[0], curves[1]).distance;
      let error = null;
      try {
        ls.align(curves[0], { ...curves[1], factors: 2 });
      } catch (e) {
        error = { isError: e instanceof Error, name: e.name, message: e.message };
      }
      const again = ls.align(curves[0], curves[1]).distance;
      const pool = await mod.createDistancePool({ size: 2 });
      const progress = [];
      const matrix = Array.from(await pool.distanceMatrix(curves, { depth: 5 }, { blockSize: 1, onProgress: (p) => progress.push(p.done) }));
      await pool.dispose();
      const src = "import { createLieshape } from '" + base + "/dist/index.js';" +
        "onmessage = async (ev) => { const ls = await createLieshape(); postMessage(ls.align(ev.data[0], ev.data[1]).distance); };";
      const worker = new Worker(URL.createObjectURL(new Blob([src], { type: 'text/javascript' })), { type: 'module' });
      const inWorker = await new Promise((resolve, reject) => {
        worker.onmessage = (ev) => resolve(ev.data);
        worker.onerror = (ev) => reject(new Error(ev.message));
        worker.postMessage([curves[0], curves[1]]);
      });
      worker.terminate();
      return { distance, again, error, matrix, progress, inWorker };
    })()`;
    const got = (await page.evaluate(script)) as {
      distance: number;
      again: number;
      inWorker: number;
      error: { isError: boolean; name: string; message: string } | null;
      matrix: number[];
      progress: number[];
    };
    expect(errors).toEqual([]);
    expect(got.distance).toBe(expected.distance);
    expect(got.again).toBe(expected.distance);
    expect(got.inWorker).toBe(expected.distance);
    expect(got.error).toMatchObject({ isError: true, name: 'LieshapeError' });
    expect(got.error!.message).toMatch(/curve b\.rotations has/);
    expect(got.matrix).toEqual(expected.matrix);
    expect(got.progress).toEqual([1, 2, 3, 4, 5, 6]);
    await page.close();
  });
});
