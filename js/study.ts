/**
 * Motion studies (thesis chapter 5) in one call: a manifest plus its ASF/AMC files in, labelled
 * distance matrices and their analysis out, under a study preset. Equals `lieshape distances
 * --manifest M --preset P --method dp|logsig` for the same preset (tested against the CLI).
 *
 * @example
 * ```ts
 * import { loadStudy } from 'lieshape';
 * const study = await loadStudy({ manifest: 'data/thesis_motions.tsv' });   // Node: a path
 * console.log(study.dp.analysis.pcaCosine.silhouetteTrueLabels);
 * ```
 * @module
 */
import type { Curve } from './curve.js';
import { checked, describeValue, invalid, LieshapeError } from './errors.js';
import { init, Lieshape } from './lieshape.js';
import { isNode } from './loader.js';
import { jointMapText, type ManifestEntry, type StudyMethod } from './mocap.js';
import { checkOptions, type PresetName } from './options.js';
import { createDistancePool, DistancePool, type Progress } from './pool/pool.js';
import { type PresetInfo, presetRaw } from './preset.js';
import type { AnalysisOptions, AnalysisReport } from './analysis.js';
import type { RawModule } from './raw.js';

/** A text with the name used for it in messages. */
export interface NamedText {
  text: string;
  name?: string;
}

/** Options of {@link loadStudy}. */
export interface LoadStudyOptions {
  /**
   * The manifest TSV (`label amc asf start end`, or `label amc asf` for whole files): in Node a path (string or file: URL); anywhere
   * a Blob/File or `{ text, name }`.
   */
  manifest: string | URL | Blob | NamedText;
  /**
   * Where the ASF/AMC files named by the manifest are. Node: a folder path (default: the
   * manifest's folder when `manifest` is a path). Browser: the File objects (e.g. an
   * `<input type=file multiple>`'s `files`), matched to the manifest's paths by their
   * `webkitRelativePath` or, failing that, by file name; or a record from path to Blob or text.
   */
  files?: string | URL | Iterable<Blob> | ArrayLike<Blob> | Record<string, Blob | string>;
  /** The study preset (default 'default'). */
  preset?: PresetName;
  /** Which distances (default both, `['dp', 'logsig']`). */
  methods?: StudyMethod[];
  /**
   * Mirror invariance (left <-> right), as `lieshape distances --mirror` / `--no-mirror`: each
   * distance is the smaller of d(a, b) and d(a, mirrored b); true or false for both methods.
   * Default: each method's preset value (`preset.dp.mirror`, `preset.logsig.mirror`; the default preset's
   * log-signature has it, its DP does not: it doubles the DP's work).
   */
  mirror?: boolean;
  /**
   * Samples per second the DP compares the clips at (the resolution policy), as `lieshape
   * distances --samples-per-second`; default the preset's (`preset.dp.align.samplesPerSecond`).
   */
  samplesPerSecond?: number;
  /**
   * The text of a mapping file (lines `canonical<TAB>joint name`, as `lieshape joints` prints),
   * as `lieshape distances --joint-map`: applied to the skeletons that have a joint it renames,
   * so one map for a BVH export leaves the CMU ASF rows alone. A map that applies to no clip is
   * an error.
   */
  jointMap?: string;
  /**
   * `'available'`: each method's curves over the preset's joints that every clip's skeleton has,
   * as `lieshape distances --joints available` (BVH rigs of other tools lack some: LAFAN1, Mixamo
   * and Bandai rigs have no upperneck, and a study of such a file fails without it); under mirror
   * invariance a joint whose partner is left out goes too ({@link Lieshape.commonJoints}).
   * {@link Study.joints} lists what each method used. BVH files are then read twice. Default:
   * the preset's joints, every clip must have them.
   */
  joints?: 'available';
  /** Options of the analysis; k defaults to the number of distinct labels. */
  analysis?: AnalysisOptions;
  /** The instance used to parse files and compute log-signatures (default: {@link init}'s). */
  lieshape?: Lieshape;
  /** The pool for the DP matrix (default: a temporary pool of the default size, disposed at the end). */
  pool?: DistancePool;
  /** Aborting rejects with `signal.reason`. */
  signal?: AbortSignal;
  /** Called as clips load and as DP blocks finish. */
  onProgress?: (progress: StudyProgress) => void;
}

/** Progress of {@link loadStudy}. */
export interface StudyProgress {
  /** 'joints': reading each clip's skeleton first, with `joints: 'available'`. */
  phase: 'joints' | 'load' | 'dp' | 'logsig';
  done: number;
  total: number;
  /** The pool's progress during 'dp'. */
  pool?: Progress;
}

/** An n x n matrix with a name and a label per row (manifest order). */
export interface LabelledMatrix {
  /** AMC file names (without folders). */
  names: string[];
  labels: string[];
  n: number;
  /** Row-major n x n. */
  data: Float64Array;
}

/** One method's result. */
export interface StudyMethodResult {
  distances: LabelledMatrix;
  /** PCA-cosine, k-medoids, cMDS, silhouettes on the matrix (see {@link Lieshape.analyze}). */
  analysis: AnalysisReport;
}

/** One clip of the manifest. */
export interface StudyClip {
  name: string;
  label: string;
  /** Manifest line. */
  line: number;
  /** The frame range used (zero-based, end-exclusive; a whole-file row: 0 to the clip's frame count). */
  start: number;
  end: number;
}

/** What {@link loadStudy} returns. */
export interface Study {
  preset: PresetInfo;
  clips: StudyClip[];
  /** The canonical joints each method's curves are over (the preset's, or fewer with `joints: 'available'`). */
  joints: Partial<Record<StudyMethod, string[]>>;
  dp?: StudyMethodResult;
  logsig?: StudyMethodResult;
}

const OPTIONS = ['manifest', 'files', 'preset', 'methods', 'mirror', 'samplesPerSecond', 'jointMap', 'joints', 'analysis', 'lieshape', 'pool', 'signal', 'onProgress'] as const;

interface RawSkeleton {
  load(text: string, file: string): { name: string; bones: number } | undefined;
  curve(amc: string, amcFile: string, options: object): { curve: Curve; frames: number; jointMapApplies?: boolean } | undefined;
  mappedJoints(mapText: string): string[] | undefined;
  delete(): void;
}

type StudyRaw = RawModule & { StudySkeleton: new () => RawSkeleton };

// Hidden from bundlers: these imports only ever run under Node.
const nodeFs = 'node:fs/promises';
const nodePath = 'node:path';
const nodeUrl = 'node:url';

type Reader = (path: string, entry: ManifestEntry, field: 'amc' | 'asf') => Promise<string>;

function fileError(manifest: string, entry: ManifestEntry, field: 'amc' | 'asf', problem: string): LieshapeError {
  return new LieshapeError('ParseError', `${manifest}:${entry.line}: ${field}: ${problem}`, { file: manifest, line: entry.line, field });
}

async function readManifest(m: LoadStudyOptions['manifest']): Promise<{ text: string; name: string; folder: string | null }> {
  if (typeof m === 'string' || m instanceof URL) {
    if (!isNode) invalid('manifest: a path works only under Node; pass a File/Blob or { text, name } in browsers');
    const fs = (await import(/* webpackIgnore: true */ /* @vite-ignore */ nodeFs)) as typeof import('node:fs/promises');
    const path = (await import(/* webpackIgnore: true */ /* @vite-ignore */ nodePath)) as typeof import('node:path');
    const url = (await import(/* webpackIgnore: true */ /* @vite-ignore */ nodeUrl)) as typeof import('node:url');
    const file = m instanceof URL ? url.fileURLToPath(m) : m;
    let text: string;
    try {
      text = await fs.readFile(file, 'utf8');
    } catch (e) {
      throw new LieshapeError('ParseError', `${file}: cannot read the manifest (${(e as Error).message})`, { file });
    }
    return { text, name: file, folder: path.dirname(file) };
  }
  if (typeof Blob !== 'undefined' && m instanceof Blob) return { text: await m.text(), name: (m as Blob & { name?: string }).name ?? 'manifest.tsv', folder: null };
  if (m !== null && typeof m === 'object' && typeof (m as NamedText).text === 'string')
    return { text: (m as NamedText).text, name: (m as NamedText).name ?? 'manifest.tsv', folder: null };
  return invalid(`manifest must be a path (Node), a File/Blob or { text, name }, got ${describeValue(m)}`);
}

async function folderReader(folder: string, manifest: string): Promise<Reader> {
  const fs = (await import(/* webpackIgnore: true */ /* @vite-ignore */ nodeFs)) as typeof import('node:fs/promises');
  const path = (await import(/* webpackIgnore: true */ /* @vite-ignore */ nodePath)) as typeof import('node:path');
  return async (rel, entry, field) => {
    const file = path.resolve(folder, rel); // as the CLI's folder / rel
    try {
      return await fs.readFile(file, 'utf8');
    } catch (e) {
      const code = (e as { code?: string }).code;
      throw fileError(manifest, entry, field, code === 'ENOENT' ? `file not found: ${file}` : `cannot read ${file} (${(e as Error).message})`);
    }
  };
}

function blobReader(files: Exclude<LoadStudyOptions['files'], string | URL | undefined>, manifest: string): Reader {
  // Each file by its path as given (webkitRelativePath, name or record key, '/'-separated).
  const given: [string, Blob | string][] = [];
  const add = (p: string, f: Blob | string) => given.push([p.replace(/\\/g, '/'), f]);
  const list: unknown[] | null =
    typeof (files as Iterable<Blob>)[Symbol.iterator] === 'function' ? Array.from(files as Iterable<Blob>) : typeof (files as ArrayLike<Blob>).length === 'number' ? Array.from(files as ArrayLike<Blob>) : null;
  if (list) {
    list.forEach((f, i) => {
      if (typeof Blob === 'undefined' || !(f instanceof Blob)) invalid(`files[${i}] is not a File/Blob`);
      const named = f as Blob & { name?: string; webkitRelativePath?: string };
      add(named.webkitRelativePath || named.name || `file ${i}`, f);
    });
  } else {
    for (const [p, f] of Object.entries(files as Record<string, Blob | string>)) {
      if (typeof f !== 'string' && !(typeof Blob !== 'undefined' && f instanceof Blob)) invalid(`files['${p}'] is neither a Blob nor a string`);
      add(p, f);
    }
  }
  const listed = (ps: string[]) => ps.slice(0, 3).join(', ') + (ps.length > 3 ? ` and ${ps.length - 3} more` : '');
  return async (rel, entry, field) => {
    const norm = rel.replace(/\\/g, '/');
    const base = norm.split('/').pop()!;
    // A file given with folders is the manifest's file when its path ends in the manifest's path;
    // one given by name alone (an <input type=file multiple>), when the names agree. A file of the
    // same name in another folder is another file, never taken in its place.
    const byPath = given.filter(([p]) => p === norm || p.endsWith(`/${norm}`));
    const exact = byPath.filter(([p]) => p === norm);
    const byName = given.filter(([p]) => !p.includes('/') && p === base);
    const found = exact.length === 1 ? exact : byPath.length > 0 ? byPath : byName;
    if (found.length > 1)
      throw fileError(manifest, entry, field, `${found.length} of the files given can be ${rel} (${listed(found.map(([p]) => p))}); give their folders (webkitRelativePath or record keys) so that one path matches`);
    if (found.length === 0) {
      const elsewhere = given.filter(([p]) => p.split('/').pop() === base).map(([p]) => p);
      throw fileError(
        manifest, entry, field,
        `file not found among the files given: ${rel}${elsewhere.length > 0 ? ` (${listed(elsewhere)} ${elsewhere.length === 1 ? 'has' : 'have'} its name in another folder)` : ''}`,
      );
    }
    const f = found[0]![1];
    return typeof f === 'string' ? f : f.text();
  };
}

const tick = () => new Promise<void>((resolve) => setTimeout(resolve, 0));

function permuted(D: Float64Array, n: number, order: number[]): Float64Array {
  // D is in `order`'s sequence; return it in manifest order.
  const pos = new Int32Array(n);
  order.forEach((orig, k) => (pos[orig] = k));
  const out = new Float64Array(n * n);
  for (let i = 0; i < n; ++i) for (let j = 0; j < n; ++j) out[i * n + j] = D[pos[i]! * n + pos[j]!]!;
  return out;
}

/**
 * Loads a motion study: reads the manifest and the files it names, parses each ASF once and
 * only the frames each row uses (a BVH row, asf `-`, is parsed whole: its skeleton is in it), builds the preset's curves, computes the DP matrix on a worker
 * pool and the log-signature matrix (4.28), and analyses both (k = number of labels).
 */
export async function loadStudy(options: LoadStudyOptions): Promise<Study> {
  const o = checkOptions(options, OPTIONS, 'loadStudy option') as unknown as LoadStudyOptions;
  if (o.manifest === undefined) invalid('loadStudy needs options.manifest');
  const methods = o.methods ?? ['dp', 'logsig'];
  if (!Array.isArray(methods) || methods.length === 0 || methods.some((m) => m !== 'dp' && m !== 'logsig'))
    invalid(`methods must be a non-empty array of 'dp' and 'logsig', got ${Array.isArray(methods) ? JSON.stringify(methods) : describeValue(methods)}`);
  const twice = methods.find((m, i) => methods.indexOf(m) !== i);
  if (twice !== undefined) invalid(`methods lists '${twice}' twice (${JSON.stringify(methods)}): give each method once`);
  if (o.lieshape !== undefined && !(o.lieshape instanceof Lieshape))
    invalid(`lieshape must be an instance from createLieshape() or init(), got ${describeValue(o.lieshape)}`);
  if (o.pool !== undefined && !(o.pool instanceof DistancePool))
    invalid(`pool must be a pool from createDistancePool(), got ${describeValue(o.pool)}`);
  if (o.files !== undefined && (o.files === null || (typeof o.files !== 'string' && typeof o.files !== 'object')))
    invalid(`files must be a folder (a path or file: URL), File/Blob objects, or a map of paths to Blobs or texts; got ${describeValue(o.files)}`);
  if (o.onProgress !== undefined && typeof o.onProgress !== 'function') invalid(`onProgress must be a function, got ${describeValue(o.onProgress)}`);
  const presetName: PresetName = o.preset ?? 'default';
  if (o.samplesPerSecond !== undefined && !(typeof o.samplesPerSecond === 'number' && Number.isFinite(o.samplesPerSecond)))
    invalid(`samplesPerSecond must be a finite number, got ${describeValue(o.samplesPerSecond)}`);
  // Its range is checked by the core with the other alignment options.
  const dpOptions = { preset: presetName, ...(o.samplesPerSecond !== undefined ? { samplesPerSecond: o.samplesPerSecond } : {}) };
  const signal = o.signal;
  const check = () => {
    if (signal?.aborted) throw signal.reason;
  };
  check();
  const ls = o.lieshape ?? (await init());
  const preset = ls.preset(presetName);
  const manifest = await readManifest(o.manifest);
  const entries = ls.parseManifest(manifest.text, { file: manifest.name });
  if (entries.length < 2) invalid(`${manifest.name}: a study needs at least 2 clips, the manifest has ${entries.length}`);

  let read: Reader;
  if (o.files === undefined) {
    if (manifest.folder === null) invalid('options.files is needed when the manifest is not a path');
    read = await folderReader(manifest.folder, manifest.name);
  } else if (typeof o.files === 'string' || o.files instanceof URL) {
    if (!isNode) invalid('files: a folder path works only under Node; pass File objects in browsers');
    const url = (await import(/* webpackIgnore: true */ /* @vite-ignore */ nodeUrl)) as typeof import('node:url');
    read = await folderReader(o.files instanceof URL ? url.fileURLToPath(o.files) : o.files, manifest.name);
  } else {
    read = blobReader(o.files, manifest.name);
  }

  const raw = presetRaw(ls.raw) as unknown as StudyRaw;
  const mapText = jointMapText(o.jointMap);
  const mapOption = mapText !== undefined ? { jointMap: mapText } : {};
  let mapApplied = false;
  const skeletons = new Map<string, RawSkeleton>();
  const curves: Record<StudyMethod, Curve[]> = { dp: [], logsig: [] };
  // With mirror: the curves of the mirrored clips, in the same order.
  if (o.mirror !== undefined && typeof o.mirror !== 'boolean') invalid(`mirror must be true or false, got ${describeValue(o.mirror)}`);
  const mirror: Record<StudyMethod, boolean> = { dp: o.mirror ?? preset.dp.mirror, logsig: o.mirror ?? preset.logsig.mirror };
  const mirrored: Record<StudyMethod, Curve[]> = { dp: [], logsig: [] };
  const variants = (m: StudyMethod) => (mirror[m] ? [false, true] : [false]);
  const used: { start: number; end: number }[] = [];  // each clip's frame range, whole files resolved
  const report = (p: StudyProgress) => o.onProgress?.(p);
  // An error of a row that names no file and line (a frame range past the clip's end, a joint
  // the skeleton lacks) is given the manifest's, as the CLI's study does.
  const located = (err: unknown, e: ManifestEntry): unknown => {
    if (!(err instanceof LieshapeError) || err.file !== undefined) return err;
    const field = /frame range/.test(err.message) ? 'start/end' : 'amc';
    return new LieshapeError(err.kind, `${manifest.name}:${e.line}: ${field}: ${err.message}`, { file: manifest.name, line: e.line, field });
  };
  if (o.joints !== undefined && o.joints !== 'available')
    invalid(`joints must be 'available' (the preset's joints that every clip has) or left out, got ${describeValue(o.joints)}`);
  // With joints: 'available', the joints of each method's curves (absent: the preset's).
  const jointsFor: Partial<Record<StudyMethod, string[]>> = {};
  const jointsOption = (m: StudyMethod) => (jointsFor[m] ? { joints: jointsFor[m] } : {});
  try {
    if (o.joints === 'available') {
      const lists: string[][] = [];
      for (const [i, e] of entries.entries()) {
        check();
        try {
          lists.push(await mappedJoints(e));
        } catch (err) {
          throw located(err, e);
        }
        report({ phase: 'joints', done: i + 1, total: entries.length });
        await tick();
      }
      for (const m of methods) {
        const wanted = preset[m].joints;
        if (wanted.length === 0) continue;  // the thesis's slots: no joints to choose from
        const kept = ls.commonJoints(lists, wanted, { mirror: mirror[m] });
        if (kept.length === 0) invalid(`joints 'available': none of the preset's ${m} joints is found in every clip's skeleton (${entries.length} clips)`);
        jointsFor[m] = kept;
      }
    }
    for (const [i, e] of entries.entries()) {
      check();
      try {
        await loadRow(i, e);
      } catch (err) {
        throw located(err, e);
      }
    }
  } finally {
    for (const sk of skeletons.values()) sk.delete();
  }

  async function skeletonOf(e: ManifestEntry): Promise<RawSkeleton> {
    let sk = skeletons.get(e.asf);
    if (sk === undefined) {
      const text = await read(e.asf, e, 'asf');
      sk = new raw.StudySkeleton();
      skeletons.set(e.asf, sk);
      checked(raw, sk.load(text, e.asf));
    }
    return sk;
  }

  /** The canonical joints a row's skeleton maps (with the jointMap where it applies). */
  async function mappedJoints(e: ManifestEntry): Promise<string[]> {
    if (!/\.bvh$/i.test(e.amc)) return checked(raw, (await skeletonOf(e)).mappedJoints(mapText ?? ''));
    const clip = ls.loadBvhClip({ bvh: await read(e.amc, e, 'amc'), bvhFile: e.amc, ...mapOption });
    try {
      return clip.jointMapping(clip.info.jointMapApplies === true ? mapOption : {}).joints.map((j) => j.canonical);
    } finally {
      clip.dispose();
    }
  }
  // As the CLI's study: a map that renames no joint of any clip is a mistake (a map for another rig).
  if ('jointMap' in mapOption && entries.length > 1 && !mapApplied)
    invalid(
      "jointMap names no joint of any clip's skeleton (it is applied to the skeletons that have at least one of its " +
        'joints); check its joint names against MocapClip.jointMapping() or `lieshape joints`',
    );

  async function loadRow(i: number, e: ManifestEntry): Promise<void> {
    if (/\.bvh$/i.test(e.amc)) {
      // A BVH row (asf '-'): the file holds its skeleton; joints are mapped onto CMU's, and its
      // Frame Time gives the curve's duration (MocapClip.curve), as the CLI's study does.
      const clip = ls.loadBvhClip({ bvh: await read(e.amc, e, 'amc'), bvhFile: e.amc, ...mapOption });
      try {
        const end = e.end ?? clip.info.frames;
        used.push({ start: e.start, end });
        if (clip.info.jointMapApplies === true) mapApplied = true;
        try {
          for (const m of methods)
            for (const v of variants(m))
              (v ? mirrored : curves)[m].push(clip.curve({ preset: presetName, method: m, start: e.start, end, mirrored: v, ...mapOption, ...jointsOption(m) }));
        } catch (err) {
          // A map for another rig: say that it was not applied here, as the CLI's study would.
          if (err instanceof LieshapeError && clip.info.jointMapApplies === false)
            throw new LieshapeError(err.kind, `${err.message}; the jointMap renames none of this file's joints, so it was not applied to it (a map for another rig?)`, err);
          throw err;
        }
      } finally {
        clip.dispose();
      }
      report({ phase: 'load', done: i + 1, total: entries.length });
      await tick();
      return;
    }
    const sk = await skeletonOf(e);
    const amc = await read(e.amc, e, 'amc');
    let frames = 0;
    for (const m of methods)
      for (const v of variants(m)) {
        const r = checked(raw, sk.curve(amc, e.amc, { preset: presetName, method: m, start: e.start, end: e.end ?? undefined, mirrored: v, ...mapOption, ...jointsOption(m) }));
        if (r.jointMapApplies === true) mapApplied = true;
        (v ? mirrored : curves)[m].push(r.curve);
        frames = r.frames;
      }
    used.push({ start: e.start, end: e.start + frames });
    report({ phase: 'load', done: i + 1, total: entries.length });
    await tick();
  }

  const names = entries.map((e) => e.name);
  const labels = entries.map((e) => e.label);
  const n = entries.length;
  const labelled = (data: Float64Array): LabelledMatrix => ({ names, labels, n, data });
  const study: Study = {
    preset,
    joints: Object.fromEntries(methods.map((m) => [m, jointsFor[m] ?? preset[m].joints])),
    clips: entries.map((e, i) => ({ name: e.name, label: e.label, line: e.line, ...used[i]! })),
  };
  const analyse = (D: Float64Array) => ls.analyze(D, labels, o.analysis);

  if (methods.includes('logsig')) {
    const features: Float64Array[] = [];
    const mirroredFeatures: Float64Array[] = [];
    for (const [i, c] of curves.logsig.entries()) {
      check();
      features.push(ls.logSignature(c, { preset: presetName }));
      if (mirror.logsig) mirroredFeatures.push(ls.logSignature(mirrored.logsig[i]!, { preset: presetName }));
      report({ phase: 'logsig', done: i + 1, total: n });
      if (i % 8 === 7) await tick();
    }
    const D = ls.featureDistanceMatrix(features, mirror.logsig ? { mirrored: mirroredFeatures } : undefined);
    study.logsig = { distances: labelled(D), analysis: analyse(D) };
  }

  if (methods.includes('dp')) {
    // The thesis's code aligned each pair with the clip whose name sorts first as the first curve;
    // the pool aligns j to i for i < j, so such curves go to it in name order.
    const order = names.map((_, i) => i);
    if (preset.dp.firstCurveByName) order.sort((a, b) => (names[a]! < names[b]! ? -1 : names[a]! > names[b]! ? 1 : a - b));
    const pool = o.pool ?? (await createDistancePool());
    try {
      const run = {
        onProgress: (p: Progress) => report({ phase: 'dp', done: p.done, total: p.total, pool: p }),
        ...(signal ? { signal } : {}),
        ...(mirror.dp ? { mirrored: order.map((i) => mirrored.dp[i]!) } : {}),
      };
      const D0 = await pool.distanceMatrix(order.map((i) => curves.dp[i]!), dpOptions, run);
      const D = permuted(D0, n, order);
      study.dp = { distances: labelled(D), analysis: analyse(D) };
    } finally {
      if (o.pool === undefined) await pool.dispose();
    }
  }
  return study;
}
