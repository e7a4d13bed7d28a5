// The set of loaded motions: uploaded files (ASF skeletons, AMC motions, BVH files, manifests),
// pairing of each AMC with its ASF (by subject prefix, "16_05.amc" -> "16.asf", overridable; a BVH
// holds its own skeleton and its joints are mapped onto the CMU ones by the package), per-motion
// label and frame range, and parsing in the compute worker. Emits 'change' on every update.
// Files are kept as Blobs and read by the workers (web/src/compute/file_text.ts): never decoded or
// copied on the page, whose main thread a large motion file would hold.
import { type ComputeClient, ComputeError, describeError, type RestartEvent } from '../compute/client';
import { kUnreadableKind } from '../compute/file_text';

export interface SourceFile {
  name: string;
  /** The file's bytes (a dropped File, a fetched sample); posted to workers by reference. */
  data: Blob;
}

export interface Motion {
  id: number;
  /**
   * The motion's name: its AMC or BVH file name, e.g. "16_05.amc", "walk.bvh", or, when a manifest
   * cuts several windows of one file, the core's name of the window, "16_05.amc:90-220".
   */
  name: string;
  /** The file it is read from, e.g. "16_05.amc". */
  file: string;
  /** A BVH file (its own skeleton; `asf` stays ''). */
  bvh: boolean;
  label: string;
  /** Name of the ASF it is parsed with ('' when none is available). */
  asf: string;
  /** Zero-based, end-exclusive frame range used for analysis and playback. */
  start: number;
  end: number;
  /** Frames in the clip (0 until parsed). */
  frames: number;
  /** Frames per second: a BVH file's `Frame Time`, 120 for AMC (CMU's capture rate). */
  frameRate: number;
  status: 'pending' | 'ok' | 'error';
  error: string;
  /** Built-in synthetic sample (not recorded data). */
  synthetic: boolean;
  included: boolean;
  /** The compute worker holding the parsed clip. */
  worker: number;
  /** The user picked the ASF (no automatic pairing). */
  asfChosen: boolean;
  bones: string[];
  parents: Int32Array | null;
  /** Range requested by a manifest before the clip was parsed (end null: to the end of the file). */
  wantRange: { start: number; end: number | null; source: string } | null;
}

export interface ManifestRow {
  label: string;
  amc: string;
  asf: string;
  start: number;
  /** null: the whole file (`-` in start and end, or a manifest without those columns). */
  end: number | null;
  line: number;
  name: string;
}

export interface Problem {
  /** What it concerns (file name). */
  file: string;
  message: string;
}

/** Frames per second of an AMC file, which does not state it: CMU records at 120 Hz. */
export const kAmcFrameRate = 120;

const ignoredMessage = (name: string) => `${name}: not an .asf, .amc, .bvh or manifest (.tsv) file; ignored`;
const baseName = (p: string) => p.replace(/\\/g, '/').split('/').pop() ?? p;
const lower = (s: string) => s.toLowerCase();
const unreadable = (e: unknown): e is ComputeError => e instanceof ComputeError && e.kind === kUnreadableKind;
/** A worker's error about file `name`: a reason why it could not be read is put after its name. */
const fileError = (name: string, e: unknown) => (unreadable(e) ? `${name}: ${e.message}` : describeError(e));

/**
 * A manifest window's name (the core's "16_05.amc:90-220", "16_05.amc:all") renamed for frames
 * [start, end) actually used; a name without a window (a file with one row) as it is.
 */
export function windowName(name: string, start: number, end: number): string {
  const w = /^(.+):(?:\d+-\d+|all)$/.exec(name);
  return w ? `${w[1]}:${start}-${end}` : name;
}

/** "16_05.amc" -> "16"; "synthetic_walk_01.amc" -> "synthetic". */
export function subjectPrefix(amcName: string): string {
  const stem = baseName(amcName).replace(/\.(amc|bvh)$/i, '');
  const i = stem.indexOf('_');
  return i > 0 ? stem.slice(0, i) : stem;
}

/**
 * The ASF for an AMC by subject prefix among `asfNames`; the only ASF when there is one, unless
 * both name CMU subjects and they differ (35_11.amc is not 16.asf's: another subject's bone axes
 * give other joint rotations); else ''.
 */
export function pairAsf(amcName: string, asfNames: readonly string[]): string {
  const subject = subjectPrefix(amcName);
  const want = lower(`${subject}.asf`);
  const hit = asfNames.find((a) => lower(a) === want);
  if (hit) return hit;
  if (asfNames.length !== 1) return '';
  const only = asfNames[0]!;
  const other = /^(\d+)\.asf$/i.exec(baseName(only));
  if (other && /^\d+$/.test(subject) && Number(other[1]) !== Number(subject)) return '';
  return only;
}

export class MotionStore extends EventTarget {
  readonly motions: Motion[] = [];
  /** The loaded ASF files by name (the mean panel poses its curves on them too). */
  readonly asfFiles = new Map<string, Blob>();
  readonly asfErrors = new Map<string, string>();
  readonly problems: Problem[] = [];
  /** Each motion's AMC or BVH file. */
  readonly #motionFiles = new Map<number, Blob>();
  /** The latest #parseOne of each motion (an earlier one still in flight drops its result). */
  readonly #parseGeneration = new Map<number, number>();
  #nextId = 1;
  /** The parsing under way: files parsed, files to parse in all, the queues of its #parse calls. */
  #parsing: { done: number; total: number; queues: Set<Motion[]> } | null = null;
  #manifest: { file: string; rows: ManifestRow[] } | null = null;
  /** Problems the manifest's last application reported (replaced when it is applied again). */
  readonly #manifestProblems = new Set<Problem>();
  /** ASF files that came with the built-in samples. */
  readonly #sampleAsfs = new Set<string>();
  readonly #client: ComputeClient;

  constructor(client: ComputeClient) {
    super();
    this.#client = client;
    // A replaced worker lost the clips it held: parse them again, into the new worker.
    client.addEventListener('restart', (ev) => {
      const { worker, reason } = (ev as RestartEvent).detail;
      const lost = this.motions.filter((m) => m.worker === worker && m.status !== 'error');
      this.problems.push({
        file: `compute worker ${worker + 1}`,
        message: `compute worker ${worker + 1} stopped (${reason}) and was restarted; ${lost.length} motion(s) it held are reloaded`,
      });
      this.#changed();
      void (async () => {
        for (const m of lost) await this.#parseOne(m, worker);
      })();
    });
  }

  #changed(): void {
    this.dispatchEvent(new Event('change'));
  }

  get asfNames(): string[] {
    return [...this.asfFiles.keys()].sort();
  }

  /** Motions that are parsed and included, in table order. */
  get ready(): Motion[] {
    return this.motions.filter((m) => m.included && m.status === 'ok');
  }

  byId(id: number): Motion | undefined {
    return this.motions.find((m) => m.id === id);
  }

  /** Adds problems found outside the store (e.g. files that were not read). */
  report(problems: readonly Problem[]): void {
    if (problems.length === 0) return;
    this.problems.push(...problems);
    this.#changed();
  }

  clearProblems(): void {
    this.problems.length = 0;
    this.#changed();
  }

  /** Removes everything. */
  async clear(): Promise<void> {
    for (const m of this.motions) void this.#client.call('unload', [m.id], { worker: m.worker }).catch(() => undefined);
    this.motions.length = 0;
    this.asfFiles.clear();
    this.asfErrors.clear();
    this.#motionFiles.clear();
    this.#parseGeneration.clear();
    this.problems.length = 0;
    this.#manifest = null;
    this.#changed();
  }

  /**
   * Adds files (ASF, AMC, manifest TSV; others are reported and ignored), pairs, applies a
   * manifest, and parses every new or affected motion in the worker.
   */
  async addFiles(files: SourceFile[], options: { synthetic?: boolean } = {}): Promise<void> {
    const asfs = files.filter((f) => /\.asf$/i.test(f.name));
    const amcs = files.filter((f) => /\.(amc|bvh)$/i.test(f.name));
    const manifests = files.filter((f) => /\.(tsv|txt)$/i.test(f.name));
    // A user's first motions replace the built-in samples (a study of one's own clips should not
    // silently include synthetic ones); "Load synthetic samples" adds them back.
    if (!options.synthetic && amcs.length > 0 && this.motions.length > 0 && this.motions.every((m) => m.synthetic)) {
      for (const m of this.motions) {
        void this.#client.call('unload', [m.id], { worker: m.worker }).catch(() => undefined);
        this.#motionFiles.delete(m.id);
      }
      this.motions.length = 0;
      this.#manifest = null;  // the samples' own manifest
      for (const a of this.#sampleAsfs) {
        this.asfFiles.delete(a);
        this.asfErrors.delete(a);
      }
      this.problems.push({
        file: 'synthetic samples',
        message: 'The built-in synthetic samples were set aside, so your files are compared on their own ("Load synthetic samples" adds them back).',
      });
    }
    if (options.synthetic) for (const f of asfs) this.#sampleAsfs.add(f.name);
    for (const f of files)
      if (!asfs.includes(f) && !amcs.includes(f) && !manifests.includes(f))
        this.problems.push({ file: f.name, message: ignoredMessage(f.name) });

    for (const f of asfs) {
      this.asfFiles.set(f.name, f.data);
      this.asfErrors.delete(f.name);
      try {
        this.#keep([f.data], (await this.#client.call<{ copies: (Blob | null)[] }>('parseAsf', [f.name, f.data])).copies);
      } catch (e) {
        this.asfErrors.set(f.name, fileError(f.name, e));
        this.problems.push({ file: f.name, message: fileError(f.name, e) });
      }
    }
    const touched = new Set<Motion>();
    for (const f of amcs) {
      // A re-uploaded file replaces the file of every motion cut from it.
      for (const w of this.motions.filter((x) => x.file === f.name)) {
        this.#motionFiles.set(w.id, f.data);
        touched.add(w);
      }
      let m = this.motions.find((x) => x.file === f.name);
      if (!m) {
        m = {
          id: this.#nextId++,
          name: f.name,
          file: f.name,
          bvh: /\.bvh$/i.test(f.name),
          label: subjectPrefix(f.name),
          asf: '',
          start: 0,
          end: 0,
          frames: 0,
          frameRate: kAmcFrameRate,
          status: 'pending',
          error: '',
          synthetic: options.synthetic ?? false,
          included: true,
          worker: 0,
          asfChosen: false,
          bones: [],
          parents: null,
          wantRange: null,
        };
        this.motions.push(m);
      }
      this.#motionFiles.set(m.id, f.data);
      touched.add(m);
    }
    // Pair by subject prefix (unless the user chose the ASF); reparse when the ASF changed or was re-uploaded.
    for (const m of this.motions) {
      if (m.bvh) continue;
      if (!m.asfChosen) {
        const asf = pairAsf(m.file, this.asfNames);
        if (asf !== m.asf) {
          m.asf = asf;
          touched.add(m);
        }
      }
      if (asfs.some((a) => a.name === m.asf)) touched.add(m);
    }
    for (const f of manifests) {
      try {
        const rows = await this.#client.call<ManifestRow[]>('parseManifest', [f.name, f.data]);
        this.#manifest = { file: f.name, rows };
      } catch (e) {
        this.problems.push({ file: f.name, message: `${fileError(f.name, e)} (none of its rows is applied; fix it and drop it again)` });
      }
    }
    if (this.#manifest) this.#applyManifest(touched);
    this.#changed();
    await this.#parse([...touched]);
  }

  /**
   * Keeps the workers' in-memory copies of files read from disk (file_text.ts readText) in place of
   * those files, wherever they are kept: read again later, a file changed on disk since would fail.
   */
  #keep(files: readonly Blob[], copies: readonly (Blob | null)[]): void {
    files.forEach((file, k) => {
      const copy = copies[k];
      if (!copy) return;
      for (const [id, f] of this.#motionFiles) if (f === file) this.#motionFiles.set(id, copy);
      for (const [name, f] of this.asfFiles) if (f === file) this.asfFiles.set(name, copy);
    });
  }

  /** Labels, ASFs, ranges and order from the manifest (rows naming unknown files are reported). */
  #applyManifest(touched: Set<Motion>): void {
    const { file, rows } = this.#manifest!;
    // Applied again as files arrive: its earlier "not loaded" messages no longer hold.
    for (let k = this.problems.length - 1; k >= 0; --k) if (this.#manifestProblems.has(this.problems[k]!)) this.problems.splice(k, 1);
    this.#manifestProblems.clear();
    const report = (message: string) => {
      const p = { file, message };
      this.#manifestProblems.add(p);
      this.problems.push(p);
    };
    const order: Motion[] = [];
    for (const r of rows) {
      // Rows are matched to files by file name; a file with several windows gets a motion for each.
      const fileName = baseName(r.amc);
      const ofFile = this.motions.filter((x) => lower(x.file) === lower(fileName));
      let m = ofFile.find((x) => !order.includes(x));
      if (!m && ofFile.length > 0) {
        const src = ofFile[0]!;
        m = { ...src, id: this.#nextId++, status: 'pending', error: '', frames: 0, worker: 0, bones: [], parents: null };
        this.#motionFiles.set(m.id, this.#motionFiles.get(src.id) ?? new Blob());
        this.motions.push(m);
      }
      if (!m) {
        report(`${file}:${r.line}: ${fileName} is not among the loaded ${/\.bvh$/i.test(fileName) ? 'BVH' : 'AMC'} files`);
        continue;
      }
      m.name = r.name;
      m.label = r.label;
      m.wantRange = { start: r.start, end: r.end, source: `${file}:${r.line}` };
      touched.add(m);
      order.push(m);
      if (m.bvh) continue;  // asf '-': the BVH holds its skeleton
      const asf = baseName(r.asf);
      const hit = this.asfNames.find((a) => lower(a) === lower(asf));
      if (hit) m.asf = hit;
      else report(`${file}:${r.line}: skeleton ${asf} is not among the loaded ASF files`);
    }
    // Manifest rows first, in manifest order; others after.
    const rest = this.motions.filter((m) => !order.includes(m));
    this.motions.splice(0, this.motions.length, ...order, ...rest);
  }

  /** Files parsed so far of those being parsed (null: none), for the page's progress bar. */
  get parsing(): { done: number; total: number } | null {
    return this.#parsing && { done: this.#parsing.done, total: this.#parsing.total };
  }

  /** Parses motions, spread over the compute workers (each clip stays in its worker). */
  async #parse(list: Motion[]): Promise<void> {
    // Parses started while others run (more files dropped) share one progress count.
    const run = (this.#parsing ??= { done: 0, total: 0, queues: new Set() });
    const queue = [...list];
    run.total += queue.length;
    run.queues.add(queue);
    this.#changed();
    try {
      await Promise.all(
        Array.from({ length: this.#client.size }, async (_, w) => {
          for (let m = queue.shift(); m; m = queue.shift()) {
            await this.#parseOne(m, w);
            run.done++;
            this.#changed();
          }
        }),
      );
    } finally {
      run.queues.delete(queue);
      if (run.queues.size === 0 && this.#parsing === run) {
        this.#parsing = null;
        this.#changed();
      }
    }
  }

  /**
   * Stops the parsing under way: the motions not parsed yet leave the table (a file being parsed
   * in a worker finishes there and is dropped), and one problem names them.
   */
  cancelParsing(): void {
    const run = this.#parsing;
    if (!run) return;
    this.#parsing = null;
    for (const q of run.queues) q.length = 0;
    const dropped = this.motions.filter((m) => m.status === 'pending');
    for (const m of dropped) this.remove(m.id);
    if (dropped.length > 0) {
      const names = dropped.map((m) => m.name);
      this.problems.push({
        file: 'loading',
        message: `Loading cancelled: ${names.length} motion(s) not read (${names.slice(0, 3).join(', ')}${names.length > 3 ? ` and ${names.length - 3} more` : ''}); add their files again to read them.`,
      });
    }
    this.#changed();
  }

  async #parseOne(m: Motion, worker: number): Promise<void> {
    const file = this.#motionFiles.get(m.id);
    if (file === undefined) return;
    const generation = (this.#parseGeneration.get(m.id) ?? 0) + 1;
    this.#parseGeneration.set(m.id, generation);
    const superseded = () => this.#parseGeneration.get(m.id) !== generation;
    const noSkeleton = () => !m.bvh && (!m.asf || this.asfErrors.has(m.asf));
    const fail = (message: string) => {
      m.status = 'error';
      m.error = message;
      m.frames = 0;
      this.problems.push({ file: m.name, message });
      this.#changed();
    };
    if (noSkeleton()) {
      // What is wrong with the file itself comes before the missing skeleton (load checks it too).
      try {
        this.#keep([file], (await this.#client.call<{ copies: (Blob | null)[] }>('checkMotionFile', [file], { worker })).copies);
      } catch (e) {
        if (superseded()) return;
        if (unreadable(e)) return fail(fileError(m.name, e));
      }
      // A skeleton that arrived meanwhile parses the motion again.
      if (superseded() || !noSkeleton()) return;
      m.status = 'error';
      if (!m.asf) {
        const others = this.asfNames.length === 1 ? ` (${this.asfNames[0]} is another subject's: its bone axes give other joint rotations)` : '';
        m.error = `${m.name}: no skeleton; load ${subjectPrefix(m.file)}.asf or choose one${others}`;
      } else {
        m.error = `skeleton ${m.asf} could not be read: ${this.asfErrors.get(m.asf)}`;
      }
      this.#changed();
      return;
    }
    m.status = 'pending';
    this.#changed();
    try {
      if (m.worker !== worker) void this.#client.call('unload', [m.id], { worker: m.worker }).catch(() => undefined);
      m.worker = worker;
      const files = m.bvh ? [file] : [this.asfFiles.get(m.asf)!, file];
      const { info, copies } = await this.#client.call<{ info: { frames: number; frameRate: number; skeleton: { bones: string[]; parents: Int32Array } }; copies: (Blob | null)[] }>(
        m.bvh ? 'loadBvh' : 'load',
        m.bvh ? [m.id, m.file, file] : [m.id, m.asf, files[0], m.file, file],
        { worker },
      );
      this.#keep(files, copies);
      if (superseded()) return;
      // Refused here, on its own row: found only when the curves were built, it failed every motion's run.
      if (info.frames < 2) throw new Error(`${m.name}: the file has ${info.frames} frame${info.frames === 1 ? '' : 's'}; a motion needs at least 2`);
      m.frames = info.frames;
      m.frameRate = info.frameRate > 0 ? info.frameRate : kAmcFrameRate;
      m.bones = info.skeleton.bones;
      m.parents = info.skeleton.parents;
      m.status = 'ok';
      m.error = '';
      const want = m.wantRange;
      const wantEnd = want ? (want.end ?? m.frames) : 0;
      if (want && (want.start < 0 || wantEnd > m.frames || wantEnd - want.start < 2)) {
        const asked = m.name;
        m.start = 0;
        m.end = m.frames;
        // The window's name said frames that were not used ("16_05.amc:0-999" of 500 frames).
        m.name = windowName(m.name, m.start, m.end);
        this.problems.push({
          file: want.source,
          message: `${want.source}: frames [${want.start}, ${wantEnd}) lie outside ${asked} (${m.frames} frames); using all ${m.frames} frames${m.name !== asked ? `, as ${m.name}` : ''}`,
        });
      } else if (want) {
        m.start = want.start;
        m.end = wantEnd;
      } else if (!(m.end > m.start && m.end <= m.frames)) {
        m.start = 0;
        m.end = m.frames;
      }
      m.wantRange = null;
      this.#changed();
    } catch (e) {
      if (!superseded()) fail(fileError(m.name, e));
    }
  }

  /** Changes the ASF a motion is parsed with, and reparses it. */
  async setAsf(id: number, asf: string): Promise<void> {
    const m = this.byId(id);
    if (!m || m.bvh || m.asf === asf) return;
    m.asf = asf;
    m.asfChosen = true;
    await this.#parse([m]);
  }

  setLabel(id: number, label: string): void {
    const m = this.byId(id);
    if (!m) return;
    m.label = label.trim() || subjectPrefix(m.file);
    this.#changed();
  }

  setIncluded(id: number, included: boolean): void {
    const m = this.byId(id);
    if (!m) return;
    m.included = included;
    this.#changed();
  }

  /** Sets the frame range; returns an error message (and leaves it unchanged) if invalid. */
  setRange(id: number, start: number, end: number): string | null {
    const m = this.byId(id);
    if (!m) return 'no such motion';
    if (!Number.isInteger(start) || !Number.isInteger(end) || start < 0 || end > m.frames || end - start < 2)
      return `${m.name}: frame range must satisfy 0 <= start, start + 2 <= end <= ${m.frames}`;
    m.start = start;
    m.end = end;
    m.name = windowName(m.name, start, end);
    this.#changed();
    return null;
  }

  remove(id: number): void {
    const i = this.motions.findIndex((m) => m.id === id);
    if (i < 0) return;
    const [m] = this.motions.splice(i, 1);
    this.#motionFiles.delete(id);
    this.#parseGeneration.delete(id);
    void this.#client.call('unload', [id], { worker: m!.worker }).catch(() => undefined);
    this.#changed();
  }
}

/**
 * Largest file the page reads, by kind. A CMU AMC takes about 1 KB per frame, so 128 MiB holds
 * more than 100,000 frames (the core takes recordings of up to 1,000,000: kMaxRecordingSamples);
 * a larger file is surely not a motion for this page (use the CLI for batch work) and reading it
 * could take the tab down.
 */
export const FILE_LIMITS: readonly { pattern: RegExp; what: string; bytes: number }[] = [
  { pattern: /\.(amc|bvh)$/i, what: 'motion file', bytes: 128 * 2 ** 20 },
  { pattern: /\.asf$/i, what: 'skeleton (ASF) file', bytes: 8 * 2 ** 20 },
  { pattern: /\.(tsv|txt)$/i, what: 'manifest', bytes: 16 * 2 ** 20 },
];
/** Largest total of one drop. */
export const DROP_LIMIT_BYTES = 512 * 2 ** 20;

const mib = (bytes: number) => `${(bytes / 2 ** 20).toFixed(bytes < 10 * 2 ** 20 ? 1 : 0)} MiB`;

/**
 * The dropped or picked files to load (not read here: the compute workers read them). Files of
 * other kinds and files above their size limit (FILE_LIMITS, DROP_LIMIT_BYTES) are left out; each
 * is reported as a problem.
 */
export function acceptFiles(files: Iterable<File>): { sources: SourceFile[]; problems: Problem[] } {
  const problems: Problem[] = [];
  const accepted: File[] = [];
  let total = 0;
  for (const f of files) {
    const limit = FILE_LIMITS.find((l) => l.pattern.test(f.name));
    if (!limit) {
      problems.push({ file: f.name, message: ignoredMessage(f.name) });
    } else if (f.size > limit.bytes) {
      problems.push({
        file: f.name,
        message: `${f.name}: ${mib(f.size)} is too large for a ${limit.what} (at most ${mib(limit.bytes)} here); not read. Use the lieshape CLI for larger files.`,
      });
    } else if (total + f.size > DROP_LIMIT_BYTES) {
      problems.push({ file: f.name, message: `${f.name}: not read: the files dropped at once exceed ${mib(DROP_LIMIT_BYTES)}; add them in smaller groups` });
    } else {
      total += f.size;
      accepted.push(f);
    }
  }
  return { sources: accepted.map((f) => ({ name: f.name, data: f })), problems };
}

/** The built-in synthetic samples (web/public/synthetic/, generated by scripts/generate-samples.mjs). */
export async function fetchSyntheticSamples(): Promise<SourceFile[]> {
  const base = new URL('synthetic/', document.baseURI);
  const manifest = await (await fetch(new URL('synthetic_motions.tsv', base))).text();
  const names = new Set<string>(['synthetic_motions.tsv']);
  for (const line of manifest.split(/\r?\n/).slice(1)) {
    const cols = line.split('\t');
    if (cols.length >= 3) {
      names.add(cols[1]!);
      names.add(cols[2]!);
    }
  }
  return Promise.all(
    [...names].map(async (name) => {
      const r = await fetch(new URL(name, base));
      if (!r.ok) throw new Error(`built-in sample ${name}: HTTP ${r.status}`);
      return { name, data: name === 'synthetic_motions.tsv' ? new Blob([manifest]) : await r.blob() };
    }),
  );
}
