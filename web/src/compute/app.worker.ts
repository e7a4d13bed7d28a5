// The app's compute worker: one lieshape wasm instance, the parsed clips (MocapClip handles,
// keyed by the page's motion id) and stateless operations on curves. Methods are called by
// name through web/src/compute/client.ts.
import {
  createLieshape,
  type AlignOptions,
  type AnalysisOptions,
  type Curve,
  type GeodesicAlignOptions,
  type Lieshape,
  LieshapeError,
  type LogSignatureOptions,
  type MocapClip,
  type PresetName,
  type MotionCurveOptions,
  type SearchOptions,
  type TruncationStudyOptions,
} from 'lieshape';
import { kUnreadableKind, readMotionText, readText, UnreadableFile } from './file_text';
import type { Request, Response, WireError } from './protocol';
import { transferables } from './transfer';

const scope = self as unknown as {
  postMessage(m: Response, transfer?: Transferable[]): void;
  onmessage: ((ev: MessageEvent<Request>) => void) | null;
};

const ready: Promise<Lieshape> = createLieshape();
const clips = new Map<number, MocapClip>();
/** Each loaded motion's file name, for messages (the page's ids mean nothing to a user). */
const names = new Map<number, string>();
const nameOf = (id: number): string => names.get(id) ?? `motion ${id}`;

function clip(id: number): MocapClip {
  const c = clips.get(id);
  if (!c) throw new LieshapeError('InvalidArgument', `${nameOf(id)} is not loaded`);
  return c;
}

/** Frames [start, end) of motion `id` as a curve; its duration for the resolution policy (MocapClip.curve). */
function clipCurve(it: { id: number; start: number; end: number }, options: MotionCurveOptions): Curve {
  try {
    return clip(it.id).curve({ ...options, start: it.start, end: it.end });
  } catch (e) {
    // The message names the file unless the core's already does.
    const name = nameOf(it.id);
    if (e instanceof LieshapeError) throw new LieshapeError(e.kind, e.message.includes(name) ? e.message : `${name}: ${e.message}`, e);
    throw e;
  }
}

/**
 * The running search's query (searchQuery, setSearchQuery): posted once per worker rather than
 * with every file searched, whose copies of a long query (20,000 frames: 23 MB) each held the
 * page's main thread for over 100 ms.
 */
let searchQuery: Curve[] | null = null;

const methods: Record<string, (ls: Lieshape, ...args: never[]) => unknown> = {
  // Files arrive as the page's Blobs and are read here; `copies` (in the order of the files given)
  // are the in-memory copies of those that were Files, for the page to keep (file_text.ts).
  load(ls, id: number, asfName: string, asf: Blob, amcName: string, amc: Blob) {
    clips.get(id)?.dispose();
    clips.delete(id);
    names.delete(id);
    const motion = readMotionText(amc);
    let skeleton: ReturnType<typeof readText>;
    try {
      skeleton = readText(asf);
    } catch (e) {
      throw e instanceof UnreadableFile ? new UnreadableFile(`its skeleton ${asfName}: ${e.message}`) : e;
    }
    const c = ls.loadMocapClip({ asf: skeleton.text, asfFile: asfName, amc: motion.text, amcFile: amcName });
    clips.set(id, c);
    names.set(id, amcName);
    return { info: c.info, copies: [skeleton.copy, motion.copy] };
  },
  loadBvh(ls, id: number, name: string, bvh: Blob) {
    clips.get(id)?.dispose();
    clips.delete(id);
    names.delete(id);
    const motion = readMotionText(bvh);
    const c = ls.loadBvhClip({ bvh: motion.text, bvhFile: name });
    clips.set(id, c);
    names.set(id, name);
    return { info: c.info, copies: [motion.copy] };
  },
  unload(_ls, id: number) {
    clips.get(id)?.dispose();
    clips.delete(id);
    names.delete(id);
    return true;
  },
  /** Refuses an empty or binary motion file (as load does), for a motion not loaded for want of its skeleton. */
  checkMotionFile(_ls, file: Blob) {
    return { copies: [readMotionText(file).copy] };
  },
  /** Checks an ASF file (the clips parse it again with their motion). */
  parseAsf(ls, name: string, file: Blob) {
    const { text, copy } = readText(file);
    ls.parseAsf(text, { file: name });
    return { copies: [copy] };
  },
  parseManifest: (ls, name: string, file: Blob) => ls.parseManifest(readText(file).text, { file: name }),
  positions: (_ls, id: number, start: number, end: number) => clip(id).jointPositions({ start, end }),
  curves: (_ls, items: { id: number; start: number; end: number }[], options: MotionCurveOptions) => items.map((it) => clipCurve(it, options)),
  /**
   * The search compares curves before any unit-length rescaling and rescales the query and each
   * window itself (its `unitLength`), and removes each one's heading (its `heading`): a preset's
   * curve, as the core defines it (ls.preset), is split into the curve without the rescaling and
   * the heading, and the search's unitLength and heading. Hand-built curves keep their heading,
   * as the distance matrix compares them.
   */
  searchCurves(ls, options: MotionCurveOptions) {
    if (options.preset === undefined)
      return { curve: { ...options, unitLength: false }, unitLength: options.unitLength === true, heading: 'keep' };
    const p = ls.preset(options.preset)[options.method ?? 'dp'];
    return { curve: { kind: p.curves, ...(p.joints.length > 0 ? { joints: p.joints } : {}) }, unitLength: p.unitLength, heading: p.heading };
  },
  /**
   * The search's query, frames [start, end) of motion `id`, kept here for the calls of `search`
   * that follow, and a copy of it returned (for the page to hand on to the other workers).
   */
  searchQuery(_ls, id: number, start: number, end: number, options: MotionCurveOptions) {
    searchQuery = [clipCurve({ id, start, end }, options)];
    return structuredClone(searchQuery[0]);
  },
  /** Keeps `query` (another worker's searchQuery) for the calls of `search` that follow. */
  setSearchQuery(_ls, query: Curve) {
    searchQuery = [query];
    return true;
  },
  /** The kept query curve searched in the whole file of motion `id` (subsequence search). */
  search(ls, id: number, options: MotionCurveOptions, search: SearchOptions) {
    const query = searchQuery?.[0];
    if (!query) throw new LieshapeError('InvalidArgument', 'the search query is not in this compute worker (it was restarted): search again');
    const c = clip(id);
    const recording = c.curve({ ...options, start: 0, end: c.info.frames });
    return ls.searchSubsequence(query, recording, search).map((m) => ({ start: m.start, end: m.end, distance: m.distance }));
  },
  presetInfo: (ls, name: PresetName) => ls.preset(name),
  /** The canonical joints each motion's skeleton has (its joint mapping). */
  mappedJoints: (_ls, ids: number[]) => ids.map((id) => clip(id).jointMapping().joints.map((j) => j.canonical)),
  /** Lieshape.commonJoints, with the mirror partner of each joint wanted (for the page's note). */
  commonJoints: (ls, lists: string[][], wanted: string[], mirror: boolean) => ({
    kept: ls.commonJoints(lists, wanted, { mirror }),
    partners: wanted.map((j) => ls.mirrorJointName(j)),
  }),
  logSignature: (ls, curve: Curve, options: LogSignatureOptions) => ls.logSignature(curve, options),
  featureMatrix: (ls, features: Float64Array[], mirrored: Float64Array[] | null) =>
    ls.featureDistanceMatrix(features, mirrored ? { mirrored } : undefined),
  analyze: (ls, D: Float64Array, labels: Int32Array, options: AnalysisOptions) => ls.analyze(D, labels, options),
  align(ls, a: Curve, b: Curve, options: AlignOptions) {
    const r = ls.align(a, b, options);
    return { distance: r.distance, unalignedDistance: r.unalignedDistance, grid: r.grid, phi: r.phi, path: r.path, solutionGrid1: r.solutionGrid1, solutionGrid2: r.solutionGrid2 };
  },
  traceDp: (ls, a: Curve, b: Curve, options: AlignOptions) => ls.traceDp(a, b, options),
  rightLogDerivative: (ls, c: Curve) => ls.rightLogDerivative(c),
  alignGeodesic(ls, g: Curve, h: Curve, options: GeodesicAlignOptions) {
    const r = ls.alignGeodesic(g, h, options);
    return { cost: r.cost, identityCost: r.identityCost, grid: r.grid, phi: r.phi, evaluations: r.evaluations };
  },
  srvt(ls, c: Curve, options: AlignOptions) {
    const { q } = ls.srvt(c, { preset: options.preset, normalization: options.normalization, rotationWeight: options.rotationWeight, zeroTolerance: options.zeroTolerance, normalizationRotationWeight: options.normalizationRotationWeight });
    return q;
  },
  lyndonWords: (ls, dim: number, level: number) => ls.lyndonWords(dim, level),
  signatureSteps: (ls, points: Float64Array, options: { dim: number; level: number }) => ls.signatureSteps(points, options),
  truncationStudy: (ls, group: 'SO3' | 'SE3', factors: number, options: TruncationStudyOptions) => ls.truncationStudy(group, factors, options),
  syntheticCurve: (ls, group: 'SO3' | 'SE3', factors: number, first: number, samples: number, warpSeed: number | null) =>
    ls.syntheticCurve(group, factors, first, { samples, warpSeed }),
  sineDiffeomorphism: (ls, seed: number, x: Float64Array) => ls.sineDiffeomorphism(seed, x),
  // Chapter 3's perturbation experiment (3.3.4): the synthetic curve at perturbed times.
  perturbedCurve(ls, group: 'SO3' | 'SE3', factors: number, first: number, samples: number, epsilon: number, seed: number) {
    const grid = Float64Array.from({ length: samples }, (_, k) => k / (samples - 1));
    return ls.syntheticCurveAt(group, factors, first, ls.perturbedTimes(grid, epsilon, seed));
  },
  evaluate(ls, c: Curve, ts: Float64Array) {
    // Rotations (and translations) of the piecewise-geodesic curve at the given times.
    return Array.from(ts, (t) => ls.evaluate(c, t));
  },
  wittDimension: (ls, dim: number, level: number) => ls.wittDimension(dim, level),
  features: (ls) => ls.features,
  /** Test hook (tests/e2e/robustness): an uncaught error, as a trap in the worker would raise. */
  crashForTesting() {
    setTimeout(() => {
      throw new Error('crash requested by the page (test hook)');
    }, 0);
    return true;
  },
};

function wire(e: unknown): WireError {
  if (e instanceof UnreadableFile) return { kind: kUnreadableKind, message: e.message };
  if (e instanceof LieshapeError) {
    const w: WireError = { kind: e.kind, message: e.message };
    if (e.file !== undefined) w.file = e.file;
    if (e.line !== undefined) w.line = e.line;
    if (e.field !== undefined) w.field = e.field;
    return w;
  }
  return { kind: 'Error', message: e instanceof Error ? e.message : String(e) };
}

scope.onmessage = async (ev) => {
  const { id, method, args } = ev.data;
  try {
    const ls = await ready;
    const f = methods[method];
    if (!f) throw new Error(`unknown worker method '${method}'`);
    const value = (f as (ls: Lieshape, ...a: unknown[]) => unknown)(ls, ...args);
    // Return values carrying typed arrays are transferred, not copied.
    scope.postMessage({ id, ok: true, value }, transferables(value, 4));
  } catch (e) {
    // Anything but a LieshapeError (e.g. WebAssembly.RuntimeError, RangeError) or an out-of-memory
    // error leaves the instance unusable or at its peak heap: the page replaces this worker.
    const fatal = !(e instanceof LieshapeError) ? e instanceof WebAssembly.RuntimeError || e instanceof RangeError : e.kind === 'OutOfMemory' || e.kind === 'unknown';
    scope.postMessage({ id, ok: false, error: wire(e), ...(fatal ? { fatal: true as const } : {}) });
  }
};
