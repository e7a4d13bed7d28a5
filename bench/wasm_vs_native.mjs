#!/usr/bin/env node
// wasm vs native, measured in the same run, printed as ratios (issue 6, deliverable 5).
//   W1: elastic DP alignment, depth 10, two curves in SO(3)^23 with 131 samples.
//   W2: log-signature at level 3 of a 131-point path in R^69 (the thesis's mocap setting: the
//       131 right log-derivatives of a 132-sample SO(3)^23 curve taken as path points).
//   W3: reading a motion file, 16.asf + 16_15.amc from ../shared (parse only).
// Native figures: the Google Benchmark programs (build/bench/bench_dp, bench_logsig; their own
// random inputs of the same size) and the CLI on the *same* inputs as wasm (end to end: process
// start, CSV parse, compute, output; the wasm end-to-end figure includes parsing the same CSV).
// Also prints the package size (gzip of the npm pack tarball and of the .wasm).
//
//   node bench/wasm_vs_native.mjs [--runs N] [--cli build/bin/lieshape] [--bench-dir build/bench]
//                                 [--alt-wasm DIR ...]   (other builds of lieshape.mjs/.wasm, e.g. -msimd128)
// Needs `npm run build` (dist/) and the native build (scripts/build-native.sh).
import { execFileSync, spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { parseArgs } from 'node:util';
import { gzipSync } from 'node:zlib';

const root = resolve(fileURLToPath(new URL('..', import.meta.url)));
const { values: args } = parseArgs({
  options: {
    runs: { type: 'string', default: '30' },
    cli: { type: 'string', default: join(root, 'build/bin/lieshape') },
    'bench-dir': { type: 'string', default: join(root, 'build/bench') },
    'alt-wasm': { type: 'string', multiple: true, default: [] },
  },
});
const RUNS = Number(args.runs);
const { createLieshape } = await import(pathToFileURL(join(root, 'dist/index.js')).href);

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};
// Wall time and this process's CPU time per run (the computation is single-threaded, so CPU time
// is the wall time the run would take on an idle core; it is what the ratios use when the machine
// is shared).
const time = (f, runs = RUNS, warmup = 3) => {
  for (let i = 0; i < warmup; ++i) f();
  const ts = [];
  const cpu = [];
  for (let i = 0; i < runs; ++i) {
    const c0 = process.cpuUsage();
    const t0 = performance.now();
    f();
    ts.push(performance.now() - t0);
    const c = process.cpuUsage(c0);
    cpu.push((c.user + c.system) / 1000);
  }
  return { median: median(ts), min: Math.min(...ts), cpu: median(cpu) };
};
const fmt = (x) => (x === undefined || Number.isNaN(x) ? 'n/a' : x.toFixed(2));

// Deterministic smooth curves (seeded), built from exp of smooth Lie algebra paths.
function rng(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
function so3Curve(ls, samples, factors, seed) {
  const r = rng(seed);
  const c = Array.from({ length: factors * 3 }, () => [2 * r() - 1, 2 * r() - 1, 6.28 * r(), 2 * r() - 1]);
  const R = new Float64Array(samples * factors * 9);
  for (let k = 0; k < samples; ++k) {
    const t = k / (samples - 1);
    for (let f = 0; f < factors; ++f) {
      const w = [0, 1, 2].map((i) => {
        const [a, b, p, q] = c[f * 3 + i];
        return a * Math.sin(Math.PI * t + p) + b * t + 0.3 * q * Math.sin(5 * t + p);
      });
      R.set(ls.so3Exp(w), (k * factors + f) * 9);
    }
  }
  return ls.so3Curve(R, { factors });
}

// Wall time and, where /usr/bin/time exists, the child's CPU time (user + sys) per CLI run.
const gnuTime = existsSync('/usr/bin/time') ? '/usr/bin/time' : null;
function cliTime(argv, runs) {
  const ts = [];
  const cpu = [];
  for (let i = 0; i < runs; ++i) {
    const t0 = performance.now();
    if (gnuTime) {
      const r = spawnSync(gnuTime, ['-f', '%U %S', args.cli, ...argv], { encoding: 'utf8', maxBuffer: 256 << 20 });
      if (r.status !== 0) throw new Error(`${args.cli} ${argv.join(' ')} failed: ${r.stderr}`);
      const [u, sys] = r.stderr.trim().split('\n').at(-1).split(' ').map(Number);
      cpu.push((u + sys) * 1000);
    } else {
      execFileSync(args.cli, argv, { stdio: ['ignore', 'pipe', 'inherit'], maxBuffer: 256 << 20 });
    }
    ts.push(performance.now() - t0);
  }
  return { median: median(ts), min: Math.min(...ts), cpu: cpu.length ? median(cpu) : NaN };
}

// The median rows of a Google Benchmark program's benchmarks matching `filter` (skipped ones left out).
function gbenchAll(program, filter) {
  const exe = join(args['bench-dir'], program);
  if (!existsSync(exe)) return [];
  const out = execFileSync(exe, [`--benchmark_filter=${filter}`, '--benchmark_format=json', '--benchmark_repetitions=5', '--benchmark_report_aggregates_only=true'], {
    encoding: 'utf8',
    stdio: ['ignore', 'pipe', 'ignore'],
  });
  return JSON.parse(out)
    .benchmarks.filter((b) => b.aggregate_name === 'median' && !b.error_occurred)
    .map((b) => {
      const scale = { ns: 1e-6, us: 1e-3, ms: 1, s: 1e3 }[b.time_unit];
      return { ms: b.real_time * scale, cpu: b.cpu_time * scale, name: b.run_name, label: b.label ?? '' };
    });
}
const gbench = (program, filter) => gbenchAll(program, filter)[0];

async function altModule(dir) {
  const { default: factory } = await import(pathToFileURL(join(resolve(dir), 'lieshape.mjs')).href);
  const mod = await WebAssembly.compile(readFileSync(join(resolve(dir), 'lieshape.wasm')));
  return factory({
    instantiateWasm(imports, done) {
      WebAssembly.instantiate(mod, imports).then((i) => done(i, mod));
      return {};
    },
  });
}

const ls = await createLieshape();
const tmp = mkdtempSync(join(tmpdir(), 'lieshape-bench-'));
const haveCli = existsSync(args.cli);
const rows = [];
try {
  // ---- W1 -------------------------------------------------------------------------------------
  const a = so3Curve(ls, 131, 23, 1);
  const b = so3Curve(ls, 131, 23, 2);
  const opts = { depth: 10 };
  // Enough warm-up runs for V8 to tier the hot wasm functions up (Liftoff -> TurboFan).
  const w1 = time(() => ls.align(a, b, opts), RUNS, 10);
  const textA = ls.curveToCsv(a);
  const textB = ls.curveToCsv(b);
  writeFileSync(join(tmp, 'a.csv'), textA);
  writeFileSync(join(tmp, 'b.csv'), textB);
  const w1e2e = time(() => JSON.stringify(ls.align(ls.parseCurveCsv(textA), ls.parseCurveCsv(textB), opts), (k, v) => (ArrayBuffer.isView(v) ? Array.from(v) : v)));
  const w1gb = gbench('bench_dp', '^BM_AlignDp/samples:131/depth:10/thesis:0$');
  // align starts from the default preset's DP options: spell out the library defaults ls.align uses.
  const w1cli = haveCli ? cliTime(['align', join(tmp, 'a.csv'), join(tmp, 'b.csv'), '--depth', '10', '--energy', 'squared', '--normalization', 'product', '--format', 'json'], Math.min(RUNS, 15)) : undefined;
  const w1start = haveCli ? cliTime(['--help'], Math.min(RUNS, 15)) : undefined;
  rows.push(['W1 DP depth 10, SO(3)^23, 131 samples', w1, w1gb, w1e2e, w1cli, w1start]);
  // The native DP at each register width this CPU runs (AVX-512, AVX2, SSE2): SSE2 is as wide as
  // wasm's SIMD128, so its ratio is what wasm costs beyond the vector width.
  const w1kernels = gbenchAll('bench_dp', '^BM_AlignDpKernel/');

  // ---- W2 -------------------------------------------------------------------------------------
  const haveSig = typeof ls.raw.logSignature === 'function';
  if (haveSig) {
    const c = so3Curve(ls, 132, 23, 3);
    const sigOpts = { level: 3, input: 'thesis', rotationWeight: 1 };
    const call = () => {
      const r = ls.raw.logSignature(c, sigOpts);
      if (r === undefined) throw new Error(ls.raw.takeError().message);
      return r;
    };
    const w2 = time(call, Math.max(5, Math.round(RUNS / 3)), 1);
    const eta = ls.rightLogDerivative(c);
    let csv = '';
    for (let r = 0; r < eta.rows; ++r) csv += Array.from(eta.data.subarray(r * eta.cols, (r + 1) * eta.cols), (v) => v.toPrecision(17)).join(',') + '\n';
    writeFileSync(join(tmp, 'path.csv'), csv);
    const w2gb = gbench('bench_logsig', '^BM_LogSignature_W2$');
    let w2cli;
    if (haveCli) {
      w2cli = cliTime(['logsig', '--level', '3', '--in', join(tmp, 'path.csv')], 5);
      const native = execFileSync(args.cli, ['logsig', '--level', '3', '--in', join(tmp, 'path.csv')], { encoding: 'utf8', maxBuffer: 256 << 20 })
        .trim()
        .split('\n')
        .map(Number);
      const wasm = call();
      let maxDiff = 0;
      for (let i = 0; i < native.length; ++i) maxDiff = Math.max(maxDiff, Math.abs(native[i] - wasm[i]) / Math.max(1, Math.abs(native[i])));
      console.log(`W2 check: ${wasm.length} Lyndon coordinates, max relative difference wasm vs native CLI ${maxDiff.toExponential(2)}`);
    }
    rows.push(['W2 log-signature, d = 69, level 3, 131 points', w2, w2gb, w2, w2cli, rows[0][5]]);
  } else {
    console.log('W2: the log-signature binding is not in this build (cpp/signature not bound yet)');
  }

  // ---- W3 -------------------------------------------------------------------------------------
  // Reading a motion file: 16.asf + 16_15.amc (471 frames, 376 KB) from ../shared, parse only.
  const cmu = resolve(root, '../shared/data/cmu/subjects/16');
  if (existsSync(join(cmu, '16_15.amc'))) {
    const asf = readFileSync(join(cmu, '16.asf'), 'utf8');
    const amc = readFileSync(join(cmu, '16_15.amc'), 'utf8');
    const w3 = time(() => ls.loadMocapClip({ asf, amc }).dispose(), RUNS, 3);
    const asfGb = gbench('bench_mocap', '^BM_ParseAsf$');
    const amcGb = gbench('bench_mocap', '^BM_ParseAmc$');
    const gb = asfGb && amcGb ? { ms: asfGb.ms + amcGb.ms, cpu: asfGb.cpu + amcGb.cpu, name: 'BM_ParseAsf + BM_ParseAmc' } : undefined;
    rows.push(['W3 parse 16.asf + 16_15.amc (471 frames, 376 KB)', w3, gb]);
  } else {
    console.log('W3: ../shared/data/cmu/subjects/16/16_15.amc not found (the AMC parse row is left out)');
  }

  console.log(`\nwasm vs native (median of ${RUNS} runs unless noted; ms)`);
  for (const [name, wasm, gb, wasmE2e, cli, start] of rows) {
    console.log(`\n${name}`);
    console.log(`  wasm (package API, in process)      wall ${fmt(wasm.median)} (min ${fmt(wasm.min)}), CPU ${fmt(wasm.cpu)}`);
    if (gb)
      console.log(
        `  native Google Benchmark             wall ${fmt(gb.ms)}, CPU ${fmt(gb.cpu)}   [${gb.name}]\n` +
          `  ratio wasm/native                   wall ${(wasm.median / gb.ms).toFixed(2)}, CPU ${(wasm.cpu / gb.cpu).toFixed(2)}`,
      );
    else console.log('  native Google Benchmark             n/a (build/bench not built)');
    if (cli) {
      // Same input end to end: CSV parse + compute + output (CLI: minus a bare process start).
      const net = cli.median - (start?.median ?? 0);
      const netCpu = cli.cpu - (start?.cpu ?? 0);
      console.log(`  native CLI, same input, end to end  wall ${fmt(cli.median)} (process start ${fmt(start?.median)}, net ${fmt(net)}), CPU net ${fmt(netCpu)}`);
      console.log(`  wasm, same input, end to end        wall ${fmt(wasmE2e.median)}, CPU ${fmt(wasmE2e.cpu)}   ratio CPU ${(wasmE2e.cpu / netCpu).toFixed(2)}`);
    }
  }

  if (w1kernels.length > 0) {
    console.log('\nW1 natively at each DP kernel width (BM_AlignDpKernel; wasm SIMD128 is 128 bits, as SSE2)');
    for (const k of w1kernels)
      console.log(`  ${k.label.padEnd(34)} wall ${fmt(k.ms)}, CPU ${fmt(k.cpu)}   ratio wasm/native wall ${(w1.median / k.ms).toFixed(2)}, CPU ${(w1.cpu / k.cpu).toFixed(2)}`);
  }

  for (const dir of args['alt-wasm']) {
    const M = await altModule(dir);
    const full = { depth: 10, energy: 'squared', normalization: 'product', rotationWeight: 1, lambda: 0, thesisQuirks: false, zeroTolerance: 0, normalizationRotationWeight: null, aligned: false };
    const base = time(() => ls.align(a, b, opts));
    const alt = time(() => M.alignDp(a, b, full));
    const same = M.alignDp(a, b, full).distance === ls.align(a, b, opts).distance;
    console.log(
      `\nalternative build ${dir}: W1 wall ${fmt(alt.median)} ms, CPU ${fmt(alt.cpu)} ms vs this build's wall ${fmt(base.median)} ms, CPU ${fmt(base.cpu)} ms` +
        ` (alt/this CPU ${(alt.cpu / base.cpu).toFixed(2)}); same distance bits: ${same}`,
    );
    if (typeof M.logSignature === 'function' && typeof ls.raw.logSignature === 'function') {
      const c = so3Curve(ls, 132, 23, 3);
      const o = { level: 3, input: 'thesis', rotationWeight: 1 };
      const runs = Math.max(5, Math.round(RUNS / 3));
      const b2 = time(() => ls.raw.logSignature(c, o), runs, 1);
      const a2 = time(() => M.logSignature(c, o), runs, 1);
      console.log(`  W2 wall ${fmt(a2.median)} ms, CPU ${fmt(a2.cpu)} ms vs wall ${fmt(b2.median)} ms, CPU ${fmt(b2.cpu)} ms (alt/this CPU ${(a2.cpu / b2.cpu).toFixed(2)})`);
    }
  }

  // ---- package size ---------------------------------------------------------------------------
  const pack = JSON.parse(execFileSync('npm', ['pack', '--json', '--ignore-scripts', '--pack-destination', tmp], { cwd: root, encoding: 'utf8' }))[0];
  const tgz = readFileSync(join(tmp, pack.filename));
  const wasmBytes = readFileSync(join(root, 'dist/wasm/lieshape.wasm'));
  const glue = readFileSync(join(root, 'dist/wasm/lieshape.mjs'));
  console.log('\npackage size');
  console.log(`  npm pack tarball (gzip)  ${(tgz.length / 1024).toFixed(1)} KiB  (${pack.entryCount} files, unpacked ${(pack.unpackedSize / 1024).toFixed(1)} KiB)`);
  console.log(`  lieshape.wasm            ${(wasmBytes.length / 1024).toFixed(1)} KiB, gzip ${(gzipSync(wasmBytes, { level: 9 }).length / 1024).toFixed(1)} KiB`);
  console.log(`  lieshape.mjs (glue)      ${(glue.length / 1024).toFixed(1)} KiB, gzip ${(gzipSync(glue, { level: 9 }).length / 1024).toFixed(1)} KiB`);
} finally {
  rmSync(tmp, { recursive: true, force: true });
}
