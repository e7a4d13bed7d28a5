// One analysis run: curves (compute worker) -> DP distance matrix (the package's DistancePool)
// and, at the same time, log-signatures spread over the compute workers -> d_sig* (4.28) ->
// chapter-5 analysis of each matrix. Reports progress with an ETA and stops on abort.
import type { Curve, DistancePool, PairError, PresetInfo } from 'lieshape';
import type { AnalysisReport } from 'lieshape/analysis.js';
import { clipCurves, type ComputeClient, overPresetJoints } from '../compute/client';
import { pageAdvice } from '../common/page_advice';
import type { Motion } from '../load/motions';
import { alignOptions, curveOptions, type CurveOptions, type Method, pairOrder, signatureOptions } from './method';

export interface RunProgress {
  fraction: number;
  etaMs: number | null;
  elapsedMs: number;
  text: string;
}

export interface MotionRef {
  id: number;
  name: string;
  label: string;
  start: number;
  end: number;
}

export interface RunResult {
  method: Method;
  motions: MotionRef[];
  labels: Int32Array;
  /** n x n; NaN where a pair could not be computed (listed in pairErrors). */
  dp: Float64Array;
  /** Pairs the DP could not compute (indices into motions), with the reason. */
  pairErrors: PairError[];
  /** Indices of the motions the DP analysis used: all, or those left after dropping clips with failed pairs. */
  dpAnalysed: number[];
  /** The chapter-5 analysis of dp restricted to dpAnalysed. */
  dpAnalysis: AnalysisReport;
  sig: Float64Array | null;
  sigAnalysis: AnalysisReport | null;
  /** What the run changed of the settings, and why (listed with the problems). */
  notes: string[];
  /** Milliseconds per stage. */
  timings: Record<string, number>;
  /** The DP curves' options (over the joints every motion has): the viewer aligns a picked pair over the same. */
  dpCurve: CurveOptions;
}

function curveBuffers(c: Curve): ArrayBuffer[] {
  const out = [c.grid.buffer, c.rotations.buffer] as ArrayBuffer[];
  if (c.translations) out.push(c.translations.buffer as ArrayBuffer);
  return out;
}

export function encodeLabels(names: readonly string[]): Int32Array {
  const code = new Map<string, number>();
  return Int32Array.from(names, (s) => {
    let c = code.get(s);
    if (c === undefined) code.set(s, (c = code.size));
    return c;
  });
}

/** overPresetJoints, its note added to `notes`. */
async function withAvailableJoints(
  client: ComputeClient,
  motions: readonly Motion[],
  options: CurveOptions,
  purpose: 'dp' | 'logsig',
  mirror: boolean,
  notes: string[],
): Promise<CurveOptions> {
  const { curve, note } = await overPresetJoints(client, motions, options, purpose, mirror);
  if (note)
    notes.push(
      `${purpose === 'dp' ? 'DP' : 'Log-signature'} curves over the ${note.kept} of the preset's ${note.wanted} joints that every motion has${note.bothSides ? ' on both sides' : ''}; left out: ${note.leftOut}`,
    );
  return curve;
}

export async function runAnalysis(
  client: ComputeClient,
  pool: DistancePool,
  motions: readonly Motion[],
  method: Method,
  signal: AbortSignal,
  onProgress: (p: RunProgress) => void,
): Promise<RunResult> {
  const t0 = performance.now();
  const timings: Record<string, number> = {};
  const refs: MotionRef[] = motions.map((m) => ({ id: m.id, name: m.name, label: m.label, start: m.start, end: m.end }));
  const n = refs.length;
  if (n < 2) throw new Error('Load at least two motions to compute a distance matrix.');
  const labels = encodeLabels(refs.map((r) => r.label));
  const distinct = new Set(labels).size;
  const k = Math.min(method.k, n);

  onProgress({ fraction: 0, etaMs: null, elapsedMs: 0, text: 'Building curves…' });
  const notes: string[] = [];
  const dpCurveOptions = await withAvailableJoints(client, motions, curveOptions(method, 'dp'), 'dp', method.mirror, notes);
  const curves = await clipCurves<Curve>(client, motions, dpCurveOptions);
  // Mirror invariance: the curves of the mirrored clips too (each pair then costs two DPs).
  const mirroredCurves = method.mirror ? await clipCurves<Curve>(client, motions, { ...dpCurveOptions, mirrored: true }) : null;
  const sigOptions = signatureOptions(method);
  // The log-signature's mirror setting: the preset's as the core defines it, unless set.
  const sigMirror =
    method.sigMirror === 'preset' ? (await client.call<PresetInfo>('presetInfo', [sigOptions.preset])).logsig.mirror : method.sigMirror === 'on';
  let resolved: Method = { ...method, sigMirror: sigMirror ? 'on' : 'off' };
  const sigCurveOptions = await withAvailableJoints(client, motions, curveOptions(method, 'logsig'), 'logsig', sigMirror, notes);
  // Log-signature curves of their own are built after the DP (less memory in the page meanwhile).
  const sharedSigCurves = JSON.stringify(sigCurveOptions) === JSON.stringify(dpCurveOptions);
  if (signal.aborted) throw signal.reason;
  timings['curves'] = performance.now() - t0;

  // Progress weights: a DP pair and a log-signature cost roughly this many "units".
  const pairs = (n * (n - 1)) / 2;
  const withSig = method.sigLevel > 0;
  const dpUnit = 1;
  const sigUnit = withSig ? (method.sigLevel >= 3 ? 12 : 1) : 0;
  let sigTotal = sigMirror ? 2 * n : n;
  let dpDone = 0;
  let dpFraction = 0;
  let sigDone = 0;
  let scheduled = false;
  const report = () => {
    if (scheduled) return;
    scheduled = true;
    requestAnimationFrame(() => {
      scheduled = false;
      emit();
    });
  };
  // Once log-signatures are done, their measured rate replaces the prior weight (sigUnit was 4-7x
  // too heavy on whole files).
  let sigStarted: number | null = null;
  const emit = () => {
    const elapsed = performance.now() - t0;
    let f: number, eta: number | null;
    if (sigStarted !== null && sigDone > 0) {
      const remaining = ((performance.now() - sigStarted) / sigDone) * (sigTotal - sigDone);
      f = elapsed / (elapsed + remaining);
      eta = remaining;
    } else {
      const done = dpFraction * pairs * dpUnit + sigDone * sigUnit;
      f = done / (pairs * dpUnit + sigTotal * sigUnit);
      eta = f > 0.02 ? (elapsed * (1 - f)) / f : null;
    }
    onProgress({
      fraction: f,
      etaMs: eta,
      elapsedMs: elapsed,
      text: `DP ${dpDone}/${pairs} pairs${withSig ? ` · log-signatures ${sigDone}/${sigTotal}` : ''}`,
    });
  };
  emit();

  // DP in the pool first, then the log-signatures over the compute workers: at most `cores`
  // CPU-bound threads at a time, so the page's own thread always finds a core.
  const tDp = performance.now();
  const order = pairOrder(method, refs.map((r) => r.name));
  const pairErrors: PairError[] = [];
  const inOrder = (cs: Curve[]) => (order ? order.map((i) => cs[i]!) : cs);
  const ordered = await pool.distanceMatrix(inOrder(curves), alignOptions(method), {
    signal,
    ...(mirroredCurves ? { mirrored: inOrder(mirroredCurves) } : {}),
    // Copies, not transfers: a pool worker replaced during the run (out of memory) is sent the
    // curves again.
    onProgress: (p) => {
      dpDone = p.done;
      dpFraction = p.fraction;
      report();
    },
    // A pair that cannot be computed marks its own cell instead of failing the matrix.
    onPairError: (e) => {
      const a = order ? order[e.i]! : e.i;
      const b = order ? order[e.j]! : e.j;
      pairErrors.push({ ...e, i: Math.min(a, b), j: Math.max(a, b), message: pageAdvice(e.message.replace(/^curves \d+ and \d+: /, '')) });
    },
  });
  let dp = ordered;
  if (order) {
    // Back from name order to the page's order.
    dp = new Float64Array(n * n);
    for (let a = 0; a < n; ++a) for (let b = 0; b < n; ++b) dp[order[a]! * n + order[b]!] = ordered[a * n + b]!;
  }
  timings['dp'] = performance.now() - tDp;
  if (signal.aborted) throw signal.reason;
  let sig: Float64Array | null = null;
  if (withSig) {
    const tSig = performance.now();
    sigStarted = tSig;
    let sigCurves = sharedSigCurves ? curves : await clipCurves<Curve>(client, motions, sigCurveOptions);
    let sigMirrored: Curve[] | null = null;
    if (sigMirror) {
      try {
        sigMirrored = sharedSigCurves && mirroredCurves ? mirroredCurves : await clipCurves<Curve>(client, motions, { ...sigCurveOptions, mirrored: true });
      } catch (e) {
        // A skeleton whose mirror is not defined (mocap/mirror.hpp): under the preset's setting the
        // log-signatures go on without it, and say so; asked for explicitly, it is an error.
        if (method.sigMirror !== 'preset' || !(e instanceof Error) || !/mirror: /.test(e.message)) throw e;
        // (The core's message names the CLI/npm switch; here the choice is the page's.)
        const why = pageAdvice(e.message.replace(/ \(--no-mirror; npm mirror: false\)/, ''));
        notes.push(`Log-signatures computed without mirror invariance (the preset's setting): ${why}`);
        resolved = { ...resolved, sigMirror: 'off' };
        sigTotal = n;
      }
    }
    // Curves 0..n-1, then the mirrored clips' n..2n-1.
    if (sigMirrored) sigCurves = sigCurves.concat(sigMirrored);
    if (signal.aborted) throw signal.reason;
    const all = await client.map(
      sigCurves.length,
      // The curves are not needed afterwards: transfer them instead of copying.
      (i, w) => client.call<Float64Array>('logSignature', [sigCurves[i], sigOptions], { worker: w, transfer: curveBuffers(sigCurves[i]!) }),
      {
        signal,
        onDone: (d) => {
          sigDone = d;
          report();
        },
      },
    );
    const features = all.slice(0, n);
    const mirroredFeatures = sigMirrored ? all.slice(n) : null;
    sig = await client.call<Float64Array>('featureMatrix', [features, mirroredFeatures], { transfer: all.map((f) => f.buffer) });
    timings['logsig'] = performance.now() - tSig;
    if (signal.aborted) throw signal.reason;
  }

  onProgress({ fraction: 0.99, etaMs: null, elapsedMs: performance.now() - t0, text: 'Analysing (PCA-cosine, k-medoids, cMDS, silhouettes)…' });
  const tA = performance.now();
  const analysisOptions = { k, pcaComponents: Math.min(4, n), mdsDimensions: 2 };
  if (distinct < 2) {
    // Silhouettes with the true labels are undefined; the pipeline still runs.
  }
  const dpAnalysed = clipsWithoutFailures(n, pairErrors);
  if (dpAnalysed.length < 2) throw new Error(`Only ${dpAnalysed.length} motion(s) have all their DP pairs; see the problems listed.`);
  const sub = submatrix(dp, n, dpAnalysed);
  const subLabels = Int32Array.from(dpAnalysed, (i) => labels[i]!);
  const subOptions = { k: Math.min(k, dpAnalysed.length), pcaComponents: Math.min(4, dpAnalysed.length), mdsDimensions: 2 };
  const [dpAnalysis, sigAnalysis] = await Promise.all([
    client.call<AnalysisReport>('analyze', [sub, subLabels, subOptions]),
    sig ? client.call<AnalysisReport>('analyze', [sig, labels, analysisOptions], { worker: client.size > 1 ? 1 : 0 }) : Promise.resolve(null),
  ]);
  if (signal.aborted) throw signal.reason;
  timings['analysis'] = performance.now() - tA;
  timings['total'] = performance.now() - t0;
  return { method: resolved, motions: refs, labels, dp, pairErrors, dpAnalysed, dpAnalysis, sig, sigAnalysis, notes, timings, dpCurve: dpCurveOptions };
}

/** The motions left after repeatedly dropping the one with the most failed pairs, in order. */
export function clipsWithoutFailures(n: number, errors: readonly PairError[]): number[] {
  const keep = new Set(Array.from({ length: n }, (_, i) => i));
  let left = errors.slice();
  while (left.length > 0) {
    const count = new Map<number, number>();
    for (const e of left) for (const x of [e.i, e.j]) count.set(x, (count.get(x) ?? 0) + 1);
    let worst = -1;
    let most = 0;
    for (const [x, c] of count) if (c > most || (c === most && x > worst)) [worst, most] = [x, c];
    keep.delete(worst);
    left = left.filter((e) => e.i !== worst && e.j !== worst);
  }
  return [...keep].sort((a, b) => a - b);
}

/** Rows and columns `idx` of the n x n matrix m. */
export function submatrix(m: Float64Array, n: number, idx: readonly number[]): Float64Array {
  const k = idx.length;
  const out = new Float64Array(k * k);
  for (let a = 0; a < k; ++a) for (let b = 0; b < k; ++b) out[a * k + b] = m[idx[a]! * n + idx[b]!]!;
  return out;
}
