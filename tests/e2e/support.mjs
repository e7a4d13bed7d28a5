// Shared setup of the end-to-end tests: serves the built web app (web/dist, `npm run web:build`)
// with Vite's preview server, drives Debian's Chromium through playwright-core (never a
// downloaded browser; ../shared/TOOLCHAIN.md), records console errors and main-thread long
// tasks, and saves screenshots under artifacts/e2e/.
import { existsSync, mkdirSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { preview } from 'vite';

export const repo = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
export const artifacts = join(repo, 'artifacts/e2e');
export const sharedDir = resolve(process.env.LIESHAPE_SHARED_DIR ?? join(repo, '../shared'));
export const requireData = process.env.LIESHAPE_REQUIRE_DATA === '1';
export const chromiumPath = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';
export const launchArgs = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
];

/**
 * The longest main-thread task allowed during a computation (issue 7: 100 ms). On a shared,
 * overloaded machine a CPU-starved main thread can exceed it through no fault of the page;
 * LIESHAPE_E2E_LONGTASK_MS raises the limit there (the value used is printed).
 */
export const longTaskLimitMs = Number(process.env.LIESHAPE_E2E_LONGTASK_MS ?? 100);

/** Starts the preview server on a free port and Chromium; returns helpers and a close(). */
export async function startApp() {
  if (!existsSync(join(repo, 'web/dist/index.html')))
    throw new Error('web/dist is missing: run `npm run web:build` first (scripts/test.sh does)');
  mkdirSync(artifacts, { recursive: true });
  const server = await preview({
    configFile: join(repo, 'web/vite.config.mjs'),
    preview: { port: 0, host: '127.0.0.1', strictPort: false, open: false },
    logLevel: 'silent',
  });
  const url = server.resolvedUrls?.local?.[0];
  if (!url) throw new Error('vite preview did not report a URL');
  const browser = await chromium.launch({ executablePath: chromiumPath, args: launchArgs, headless: true });
  return {
    url,
    browser,
    async close() {
      await browser.close();
      await new Promise((r) => server.httpServer.close(r));
    },
  };
}

/**
 * Opens a page that records console errors, page errors and long tasks
 * (window.__longTasks: {start, duration} from a PerformanceObserver on 'longtask').
 */
export async function openPage(app, path = 'index.html') {
  const context = await app.browser.newContext({ viewport: { width: 1300, height: 1000 }, acceptDownloads: true });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(`console.error: ${m.text()}`);
  });
  page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
  await page.addInitScript(() => {
    window.__longTasks = [];
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) window.__longTasks.push({ start: e.startTime, duration: e.duration });
    }).observe({ type: 'longtask', buffered: true });
  });
  await page.goto(new URL(path, app.url).href);
  return { page, context, errors };
}

export async function screenshot(page, name) {
  await page.screenshot({ path: join(artifacts, `${name}.png`), fullPage: true });
}

/** Long tasks that overlap [t0, t1] (page performance.now() times). */
export async function longTasksBetween(page, t0, t1) {
  return page.evaluate(([a, b]) => window.__longTasks.filter((t) => t.start + t.duration >= a && t.start <= b), [t0, t1]);
}

/** Waits until the motion table has `n` parsed motions. */
export async function waitForMotions(page, n, timeout = 120_000) {
  await page.waitForFunction(
    (want) => document.querySelectorAll('#motion-table tbody td.status-ok').length >= want && !document.querySelector('#motion-table tbody td.status-pending'),
    n,
    { timeout },
  );
}

/**
 * Runs `action` under a Chromium trace; returns what it returned and the main-thread tasks over
 * 50 ms with their wall and thread-CPU times (to tell a busy page from a CPU-starved one).
 */
export async function traceMainThread(page, action) {
  const cdp = await page.context().newCDPSession(page);
  const events = [];
  cdp.on('Tracing.dataCollected', (d) => events.push(...d.value));
  await cdp.send('Tracing.start', { traceConfig: { includedCategories: ['devtools.timeline', 'disabled-by-default-devtools.timeline'] }, transferMode: 'ReportEvents' });
  const value = await action();
  const complete = new Promise((res) => cdp.once('Tracing.tracingComplete', res));
  await cdp.send('Tracing.end');
  await complete;
  await cdp.detach();
  const main = events.find((e) => e.name === 'thread_name' && e.args?.name === 'CrRendererMain');
  const tasks = events
    .filter((e) => main && e.ph === 'X' && e.name === 'RunTask' && e.pid === main.pid && e.tid === main.tid && e.dur > 50_000)
    .map((e) => ({ wallMs: Math.round(e.dur / 1000), cpuMs: Math.round((e.tdur ?? e.dur) / 1000) }));
  return { value, tasks };
}

/**
 * Clicks Compute and waits until it finished; returns page-time bounds, the status text and the
 * main-thread tasks over 50 ms (traceMainThread).
 */
export async function computeAndWait(page, timeout = 300_000) {
  const { value, tasks } = await traceMainThread(page, async () => {
    const t0 = await page.evaluate(() => performance.now());
    await page.click('#compute');
    await page.waitForFunction(() => document.body.dataset.computing !== 'true' && /Done|Failed|Cancelled/.test(document.querySelector('#progress-text').textContent), null, { timeout });
    const t1 = await page.evaluate(() => performance.now());
    return { t0, t1, text: await page.textContent('#progress-text') };
  });
  return { ...value, tasks };
}

/** "wall 112 ms / CPU 1 ms, ..." for messages. */
export function describeTasks(tasks) {
  return tasks.map((t) => `wall ${t.wallMs} ms / main-thread CPU ${t.cpuMs} ms`).join(', ') || 'none';
}

/** The heatmap's size and its count of failed cells (after a computation). */
export async function heatmapCells(page) {
  return page.evaluate(() => {
    const wrap = document.querySelector('#heatmap-figure .heatmap-wrap');
    return { n: Number(wrap.dataset.n), failed: Number(wrap.querySelector('canvas').dataset.failed) };
  });
}

// The number of non-white pixels a canvas shows (a WebGL one read back through a 2-D copy): a
// drawing that rendered nothing has almost none.
export async function canvasInk(page, selector) {
  return page.$eval(selector, (c) => {
    const t = document.createElement('canvas');
    t.width = c.width; t.height = c.height;
    const g = t.getContext('2d');
    g.drawImage(c, 0, 0);
    const px = g.getImageData(0, 0, t.width, t.height).data;
    let n = 0;
    for (let i = 0; i < px.length; i += 4) if (px[i] < 200 || px[i + 1] < 200 || px[i + 2] < 200) ++n;
    return n;
  });
}
