/**
 * Parallel distance matrices and subsequence searches: a pool of workers (Web Workers in
 * browsers, worker_threads in Node), one wasm instance each, computing blocks of curve pairs or
 * searching one recording each.
 * @module
 */
import { attached, checkMirrored, type Curve } from '../curve.js';
import type { PairError } from '../results.js';
import { checked, describeValue, invalid, LieshapeError, type LieshapeErrorKind } from '../errors.js';
import { type CompiledWasm, compileWasm, describeUrl, instantiateRaw, resolveUrlOption, type WasmSource } from '../loader.js';
import { ALIGN_OPTION_NAMES, type AlignOptions, checkOptions } from '../options.js';
import { symmetricMatrix, upperTrianglePairs } from '../pairs.js';
import { defaultPoolSize, defaultWorkerLocation, spawnWorker, type Transfer, type WorkerPort } from './platform.js';
import type { FromWorker } from './protocol.js';
import type { RawModule } from '../raw.js';
import { bindMethods, checkConstruct, CONSTRUCT } from '../handles.js';
import { checkSearchCurve, checkSearchOptions, type SearchOptions, type SubsequenceMatch } from '../search.js';

/** Progress of a distance-matrix computation or a subsequence search. */
export interface Progress {
  /** Pairs whose distance is known ({@link DistancePool.search}: recordings searched). */
  done: number;
  /** Pairs in the matrix, n(n-1)/2 ({@link DistancePool.search}: the number of recordings). */
  total: number;
  /** Milliseconds since the computation started. */
  elapsedMs: number;
  /** Estimated milliseconds to go, from the time taken so far and `fraction`; 0 in the last report. */
  etaMs: number;
  /**
   * Share of the work done, 0..1: pairs weighted by their estimated cost (a pair of long curves
   * counts for more than a pair of short ones), so it moves evenly when lengths differ.
   */
  fraction: number;
}

/** Options of {@link createDistancePool}. */
export interface PoolOptions extends WasmSource {
  /** Number of workers; default os.availableParallelism() (Node) / navigator.hardwareConcurrency. */
  size?: number;
  /**
   * Where the pool's worker script is; default dist/pool/worker.js next to the package, found with
   * `new URL('./worker.js', import.meta.url)`, which Vite and webpack 5 follow. For bundlers that
   * do not (esbuild, Rollup without a plugin): bundle `node_modules/lieshape/dist/pool/worker.js`
   * as its own ES module entry and give its URL (or, in Node, path) here; a relative one is
   * resolved against the page (browsers) or the current directory (Node).
   */
  workerUrl?: string | URL;
}

/** Per-run options of {@link DistancePool.distanceMatrix}. */
export interface RunOptions {
  /**
   * Aborting rejects the promise with `signal.reason` at once; the workers still computing its
   * blocks are terminated and replaced, so the pool's next run starts without waiting for them.
   */
  signal?: AbortSignal;
  /** Called after each finished block. */
  onProgress?: (progress: Progress) => void;
  /**
   * Pairs per block. Default: blocks of about equal estimated cost, about 24 per worker, of 1..32
   * pairs (pairs of long curves go one by one, so progress keeps moving).
   */
  blockSize?: number;
  /**
   * The caller does not need the curves afterwards: the last worker gets their arrays
   * transferred (they become detached here) instead of copies. Workers are sent the curves one
   * after the other, so when the first ones finish every pair before the last is reached (small
   * matrices), nothing is transferred and the arrays stay usable. Default false.
   */
  transferCurves?: boolean;
  /**
   * When given, a pair that cannot be computed does not fail the matrix: its entry is NaN and this
   * is called with the pair and the reason (once per failing pair, before the promise resolves).
   * Without it the first failing pair rejects the promise.
   */
  onPairError?: (error: PairError) => void;
  /**
   * Mirror invariance: the mirrored curve of every curve (same order; see
   * {@link CurveSetOptions.mirrored}). Entry (i, j) is then the smaller of d_S*(c_i, c_j) and
   * d_S*(c_i, mirror c_j), each pair costing two DPs.
   */
  mirrored?: readonly Curve[];
}

/** Per-run options of {@link DistancePool.search}: those of {@link RunOptions} that apply, and one of its own. */
export interface SearchRunOptions {
  /**
   * Aborting rejects the promise with `signal.reason` at once; the workers still searching a
   * recording are terminated and replaced, so the pool's next run starts without waiting for them.
   */
  signal?: AbortSignal;
  /** Called after each searched recording (`done` / `total` count recordings). */
  onProgress?: (progress: Progress) => void;
  /**
   * The caller does not need the recordings afterwards: each is transferred to the worker that
   * searches it (its arrays become detached here) instead of copied. The query is always copied.
   * Default false.
   */
  transferCurves?: boolean;
  /**
   * When given, a recording that cannot be searched does not fail the run: its entry is `null`
   * and this is called with its index and the reason (once per failing recording, before the
   * promise resolves). Without it the first failing recording rejects the promise.
   */
  onRecordingError?: (error: RecordingError) => void;
}

/** A recording that could not be searched ({@link SearchRunOptions.onRecordingError}). */
export interface RecordingError {
  /** Position of the recording in the `recordings` argument. */
  index: number;
  kind: LieshapeErrorKind;
  /** The reason, naming the recording by its index. */
  message: string;
}

interface Slot {
  /** Position in the pool (0-based); a replacement takes the same index. */
  index: number;
  port: WorkerPort;
  /** False once the worker died or is being retired; nothing more is sent to it. */
  alive: boolean;
  /** Blocks sent and not yet answered (of any job). */
  inflight: number;
  /** The job whose curves this worker has been sent. */
  job: number;
}

interface Job {
  id: number;
  pairs: Int32Array;
  /** Block b holds pairs blockStart[b] .. blockStart[b + 1] - 1. */
  blockStart: Int32Array;
  /** Cumulative estimated cost: cost[k] = cost of pairs 0..k-1. */
  cost: Float64Array;
  doneCost: number;
  blocks: number;
  nextBlock: number;
  doneBlocks: number;
  donePairs: number;
  distances: Float64Array;
  started: number;
  run: RunOptions;
  /** What a replacement worker is sent to join the job: the curves, then their mirrors (if any). */
  curves: readonly Curve[];
  /** Number of mirrored curves at the end of `curves` (0 or n). */
  mirrored: number;
  options: AlignOptions;
  /** Set for a subsequence search: block b searches recording b. */
  search: SearchWork | null;
  /** Settles the promise with the job's result. */
  resolve: () => void;
  reject: (e: unknown) => void;
  n: number;
  finished: boolean;
}

interface SearchWork {
  query: Curve;
  recordings: readonly Curve[];
  options: SearchOptions;
  /** Whether recording k's arrays may be transferred (transferCurves, and none of them sent again later). */
  own: boolean[];
  matches: (SubsequenceMatch[] | null)[];
  onError: ((e: RecordingError) => void) | undefined;
}

/** Curves sent to a worker per task (see #sendJob). */
const CHUNK_BYTES = 4 * 2 ** 20;

const now = () => (typeof performance !== 'undefined' ? performance.now() : Date.now());

/**
 * A pool of workers for distance matrices ({@link DistancePool.distanceMatrix}) and subsequence
 * searches in many recordings ({@link DistancePool.search}). The result is bit-identical to
 * {@link Lieshape.distanceMatrix} / {@link Lieshape.searchSubsequence} (every pair is computed by
 * the same wasm code, independently), whatever the pool size, block size or scheduling. One run
 * is computed at a time; further calls wait their turn.
 *
 * In Node the workers keep the process alive only while a matrix is being computed: a script
 * that forgets `dispose()` still exits when its work is done. Dispose the pool (or use
 * `await using`) to free the workers earlier.
 */
export class DistancePool {
  readonly #wasmModule: CompiledWasm;
  /** The `workerUrl` option, or undefined for dist/pool/worker.js. */
  readonly #workerUrl: URL | undefined;
  readonly #slots: Slot[] = [];
  #job: Job | null = null;
  #nextJobId = 1;
  #queue: Promise<unknown> = Promise.resolve();
  /** Replacements being started; a new computation waits for them. */
  readonly #starting = new Set<Promise<void>>();
  #restarts = 0;
  #broken: Error | null = null;
  #disposed = false;
  /** A wasm instance on this thread for the cost model (#pairCosts). */
  #costModule: Promise<RawModule> | null = null;

  /** Made by {@link createDistancePool}; plain JS `new DistancePool()` throws. */
  private constructor(token: typeof CONSTRUCT, wasmModule: CompiledWasm, workerUrl: URL | undefined) {
    checkConstruct(token, 'DistancePool', 'await createDistancePool()');
    this.#wasmModule = wasmModule;
    this.#workerUrl = workerUrl;
    bindMethods(this);
  }

  /** @internal */
  static create(wasmModule: CompiledWasm, workerUrl?: URL): DistancePool {
    return new DistancePool(CONSTRUCT, wasmModule, workerUrl);
  }

  /** Starts `size` workers. @internal */
  async start(size: number): Promise<void> {
    try {
      await Promise.all(Array.from({ length: size }, (_, k) => this.#spawn(k)));
    } catch (e) {
      await Promise.all(this.#slots.map((s) => s.port.terminate()));
      throw e;
    }
    for (const slot of this.#slots) slot.port.keepAlive(false);
  }

  /** Number of workers. */
  get size(): number {
    return this.#slots.length;
  }

  /**
   * Workers replaced so far: a worker that dies (a trap, a crash) is replaced and the running
   * computation rejected with a `WorkerError` naming it; a worker that ran out of wasm memory is
   * replaced after its block (a wasm heap never shrinks, so this gives the memory back) and the
   * computation goes on. Either way the pool stays usable. (Workers terminated because they were
   * still computing blocks of an aborted or failed run are replaced too, but not counted here.)
   */
  get restarts(): number {
    return this.#restarts;
  }

  /** Test hook: makes worker `index` throw an uncaught error (it dies and is replaced). @internal */
  crashWorkerForTesting(index: number): void {
    this.#slots[index]?.port.post({ type: 'crash' });
  }

  /**
   * Cumulative estimated cost of the pairs: the core's model (batch/pair_cost.hpp, the one sharding
   * uses) at each curve's effective sample count under the alignment options, from a wasm instance
   * of this thread made on first use.
   */
  async #pairCosts(curves: readonly Curve[], pairs: Int32Array, options: AlignOptions): Promise<Float64Array> {
    const raw = await this.#raw();
    const samples = Int32Array.from(curves, (c) => c.samples);
    const seconds = Float64Array.from(curves, (c) => c.seconds ?? 0);
    return checked(raw, raw.estimatedPairCosts(samples, seconds, pairs, options));
  }

  /** The wasm instance of this thread (cost model, checks), made on first use. */
  #raw(): Promise<RawModule> {
    this.#costModule ??= instantiateRaw({ wasmModule: this.#wasmModule }).catch((e: unknown) => {
      this.#costModule = null; // the next computation tries again
      throw e;
    });
    return this.#costModule;
  }

  /** Starts a worker in slot `index` (first start or replacement). */
  async #spawn(index: number): Promise<Slot> {
    let port: WorkerPort;
    try {
      port = await spawnWorker(this.#workerUrl);
    } catch (e) {
      throw await this.#startError(e);
    }
    const slot: Slot = { index, port, alive: false, inflight: 0, job: 0 };
    this.#slots[index] = slot;
    await new Promise<void>((resolve, reject) => {
      port.listen(
        (m) => {
          if (m.type === 'ready') {
            slot.alive = true;
            resolve();
          } else if (m.type === 'initError') reject(LieshapeError.fromRaw(m.error));
          else if (slot.alive) this.#onWorkerMessage(slot, m);
        },
        (e) => {
          if (!slot.alive) this.#startError(e).then(reject, reject);
          else this.#onWorkerDeath(slot, e);
        },
      );
      port.post({ type: 'init', wasmModule: this.#wasmModule });
    });
    return slot;
  }

  /** A worker script that could not be started at all: where it was looked for, and what to do. */
  async #startError(e: unknown): Promise<LieshapeError> {
    const url = this.#workerUrl ?? defaultWorkerLocation();
    const hint = this.#workerUrl
      ? 'Check the workerUrl option: it must point to node_modules/lieshape/dist/pool/worker.js, or to that file bundled as an ES module'
      : 'A bundler that does not follow new URL(..., import.meta.url) (esbuild, Rollup) left it out: bundle node_modules/lieshape/dist/pool/worker.js as its own ES module entry and pass its URL (or, in Node, path) as the workerUrl option (README, "Bundler notes")';
    return new LieshapeError('LoadError', `lieshape: cannot start the pool worker ${await describeUrl(url)}: ${e instanceof Error ? e.message : String(e)}. ${hint}`);
  }

  /**
   * Retires `slot` and starts a replacement, which joins the running computation if any.
   * `restart`: counted in {@link restarts} (a worker that died or ran out of memory); false when a
   * healthy worker is retired because its block belongs to a run that was aborted or failed.
   */
  #replace(slot: Slot, restart = true): void {
    slot.alive = false;
    void slot.port.terminate().catch(() => undefined);
    if (this.#disposed) return;
    if (restart) this.#restarts++;
    const started: Promise<void> = this.#spawn(slot.index).then(
      (fresh) => {
        this.#starting.delete(started);
        if (this.#disposed) {
          void fresh.port.terminate();
          return;
        }
        const job = this.#job;
        fresh.port.keepAlive(job !== null && !job.finished);
        if (job && !job.finished) this.#sendJob(fresh, job); // it dispatches once the curves are sent
      },
      (e: unknown) => {
        this.#starting.delete(started);
        const reason = e instanceof Error ? e.message : String(e);
        this.#broken = new LieshapeError('WorkerError', `pool worker ${slot.index + 1} could not be restarted: ${reason}`);
        if (this.#job && !this.#job.finished) this.#finish(this.#job, this.#broken);
      },
    );
    this.#starting.add(started);
  }

  #onWorkerDeath(slot: Slot, e: Error): void {
    if (!slot.alive || this.#disposed) return;
    const job = this.#job;
    const error = new LieshapeError(
      'WorkerError',
      `pool worker ${slot.index + 1} of ${this.#slots.length} stopped (${e.message}); it has been replaced and the pool is usable: run the computation again`,
    );
    this.#replace(slot);
    if (job && !job.finished) this.#finish(job, error);
  }

  #onWorkerMessage(slot: Slot, m: FromWorker): void {
    if (m.type !== 'result' && m.type !== 'error' && m.type !== 'matches') return;
    slot.inflight--;
    if (m.type !== 'matches' && m.recycle) this.#replace(slot);
    const job = this.#job;
    if (job && !job.finished && m.job === job.id) {
      if (job.search) {
        // One recording per block (#dispatch): pair k of job.pairs is (query, recording k).
        if (m.type === 'error') {
          const error = recordingError(m.block, m.error.kind as LieshapeErrorKind, m.error.message);
          if (!job.search.onError) {
            this.#finish(job, LieshapeError.fromRaw({ ...m.error, message: error.message }));
            return;
          }
          try {
            job.search.onError(error);
          } catch (e) {
            this.#finish(job, e);
            return;
          }
        } else if (m.type === 'matches') job.search.matches[m.block] = m.matches;
        job.doneBlocks++;
        job.donePairs++;
        job.doneCost += job.cost[m.block + 1]! - job.cost[m.block]!;
      } else if (m.type === 'error') {
        this.#finish(job, LieshapeError.fromRaw(m.error));
        return;
      } else if (m.type === 'result') {
        const start = job.blockStart[m.block]!;
        job.distances.set(m.distances, start);
        job.doneBlocks++;
        job.donePairs += m.distances.length;
        job.doneCost += job.cost[start + m.distances.length]! - job.cost[start]!;
      }
      if (m.type === 'result' && m.errors && job.run.onPairError) {
        try {
          for (const e of m.errors) job.run.onPairError(e);
        } catch (e) {
          this.#finish(job, e);
          return;
        }
      }
      if (job.run.onProgress) {
        const elapsedMs = now() - job.started;
        const total = job.pairs.length / 2;
        const fraction = job.doneCost / job.cost[total]!;
        try {
          job.run.onProgress({
            done: job.donePairs,
            total,
            elapsedMs,
            etaMs: (elapsedMs / fraction) * (1 - fraction),
            fraction,
          });
        } catch (e) {
          this.#finish(job, e);
          return;
        }
      }
      if (job.doneBlocks === job.blocks) {
        this.#finish(job, null);
        return;
      }
    }
    this.#dispatch();
  }

  #dispatch(): void {
    const job = this.#job;
    if (!job || job.finished) return;
    for (const slot of this.#slots) {
      if (job.nextBlock >= job.blocks) return;
      if (!slot.alive || slot.inflight > 0 || slot.job !== job.id) continue;
      const block = job.nextBlock++;
      slot.inflight++;
      if (job.search) {
        const c = job.search.recordings[block]!;
        try {
          // Checked again: the caller may have transferred its arrays elsewhere meanwhile.
          const recording = job.search.own[block] ? checkedCurve(c, `recording ${block}`) : copyCurve(checkedCurve(c, `recording ${block}`));
          // A set: the caller's arrays may be views of one buffer.
          slot.port.post({ type: 'recording', job: job.id, block, recording }, [...new Set(curveBuffers(recording))]);
        } catch (e) {
          slot.inflight--; // nothing was sent: the worker need not be retired
          this.#finish(job, e);
          return;
        }
        continue;
      }
      const pairs = job.pairs.slice(2 * job.blockStart[block]!, 2 * job.blockStart[block + 1]!);
      slot.port.post({ type: 'block', job: job.id, block, pairs }, [pairs.buffer as ArrayBuffer]);
    }
  }

  #finish(job: Job, error: unknown): void {
    job.finished = true;
    if (error !== null && !this.#disposed) {
      // The run is rejected (aborted, a failing pair, a dead worker): the blocks still computing
      // are of no use, and a worker busy in wasm reads no message until its block is done (a
      // block of long curves takes seconds to minutes), so the next run would wait for them.
      // Those workers are terminated and replaced; the next run waits only for the replacements
      // to start (#starting).
      for (const slot of this.#slots) if (slot.alive && slot.inflight > 0) this.#replace(slot, false);
    }
    for (const slot of this.#slots) {
      if (!slot.alive) continue;
      slot.port.keepAlive(false);
      slot.port.post({ type: 'end', job: job.id });
    }
    if (this.#job === job) this.#job = null;
    if (error === null) job.resolve();
    else job.reject(error);
  }

  /**
   * The symmetric n x n distance matrix (row-major, zero diagonal) of d_S*, entry (i, j), i < j,
   * from aligning curve j to curve i, computed in parallel. Curves are copied to each worker as
   * transferable typed arrays (the caller's arrays stay intact).
   */
  distanceMatrix(curves: readonly Curve[], options?: AlignOptions, run: RunOptions = {}): Promise<Float64Array> {
    const result = this.#queue.then(() => this.#run(curves, options, run));
    this.#queue = result.catch(() => undefined);
    return result;
  }

  /** Throws (rejecting the run) when the pool is disposed or broken or the run was aborted. */
  #checkLive(signal: AbortSignal | undefined): void {
    if (this.#disposed) throw new LieshapeError('InvalidArgument', 'this DistancePool has been disposed');
    if (this.#broken) throw this.#broken;
    if (signal?.aborted) throw signal.reason;
  }

  async #run(curves: readonly Curve[], options: AlignOptions | undefined, runOptions: RunOptions): Promise<Float64Array> {
    const run = checkRunOptions(runOptions, RUN_OPTION_NAMES);
    while (this.#starting.size > 0) await Promise.all(this.#starting);
    const { signal } = run;
    this.#checkLive(signal);
    if (!Array.isArray(curves)) invalid(`curves must be an array of curves, got ${describeValue(curves)}`);
    const opts: AlignOptions = { ...checkOptions(options, ALIGN_OPTION_NAMES, 'alignment option'), aligned: false };
    const n = curves.length;
    const pairs = upperTrianglePairs(n);
    const total = pairs.length / 2;
    if (total === 0) return Promise.resolve(new Float64Array(n * n));
    const mirrored = checkMirrored(run.mirrored, n);
    mirrored?.forEach((c, k) => checkedCurve(c, `mirrored curve ${k}`));
    curves.forEach((c, k) => checkedCurve(c, `curve ${k}`));
    const cost = await this.#pairCosts(curves, pairs, opts);
    this.#checkLive(signal);  // the pool may have been disposed, broken or the run aborted meanwhile
    const blockStart = makeBlocks(cost, run.blockSize, this.#slots.length);

    return new Promise<Float64Array>((resolve, reject) => {
      const id = this.#nextJobId++;
      const onAbort = () => {
        if (this.#job === job && !job.finished) this.#finish(job, signal!.reason);
      };
      const job: Job = {
        id,
        pairs,
        blockStart,
        cost,
        doneCost: 0,
        blocks: blockStart.length - 1,
        nextBlock: 0,
        doneBlocks: 0,
        donePairs: 0,
        distances: new Float64Array(total),
        started: now(),
        run,
        curves: mirrored ? [...curves, ...mirrored] : curves,
        mirrored: mirrored ? n : 0,
        options: opts,
        search: null,
        n,
        finished: false,
        resolve: () => {
          signal?.removeEventListener('abort', onAbort);
          resolve(symmetricMatrix(job.n, job.pairs, job.distances));
        },
        reject: (e) => {
          signal?.removeEventListener('abort', onAbort);
          reject(e);
        },
      };
      signal?.addEventListener('abort', onAbort, { once: true });
      this.#start(job, run.transferCurves === true);
    });
  }

  /**
   * Makes `job` the running one and sends it to the workers: one after the other, each sent its
   * curves in chunks of one task each (copying the curves of 35 whole clips, 44 MB, in one task
   * took 130-290 ms of the page's thread); each starts on blocks as soon as it has them all.
   * `transferLast`: the last worker gets the caller's arrays (RunOptions.transferCurves).
   */
  #start(job: Job, transferLast: boolean): void {
    this.#job = job;
    const slots = this.#slots.filter((s) => s.alive);
    for (const slot of slots) slot.port.keepAlive(true);
    const post = (k: number) => {
      if (job.finished || k >= slots.length) return;
      const slot = slots[k]!;
      const next = () => setTimeout(() => post(k + 1), 0);
      if (slot.alive && this.#slots[slot.index] === slot) this.#sendJob(slot, job, transferLast && k === slots.length - 1, next);
      else next();
    };
    post(0);
  }

  /**
   * Searches `query` in each recording, in parallel (one recording per worker task): entry k is
   * what {@link Lieshape.searchSubsequence}(query, recordings[k], options) returns, bit for bit
   * (the same wasm code searches each pair), whatever the pool size or scheduling. Runs wait
   * their turn with the distance matrices. Curves are copied to the workers as transferable
   * typed arrays (the caller's arrays stay intact) unless `transferCurves` is set.
   *
   * A recording that cannot be searched rejects the promise with the reason, naming the recording
   * by its index (`recording 2: ...`); with `onRecordingError` its entry is `null` instead and the
   * others are searched.
   */
  search(query: Curve, recordings: readonly Curve[], options?: SearchOptions, run?: SearchRunOptions & { onRecordingError?: undefined }): Promise<SubsequenceMatch[][]>;
  search(query: Curve, recordings: readonly Curve[], options: SearchOptions | undefined, run: SearchRunOptions): Promise<(SubsequenceMatch[] | null)[]>;
  search(query: Curve, recordings: readonly Curve[], options?: SearchOptions, run: SearchRunOptions = {}): Promise<(SubsequenceMatch[] | null)[]> {
    const result = this.#queue.then(() => this.#runSearch(query, recordings, options, run));
    this.#queue = result.catch(() => undefined);
    return result;
  }

  async #runSearch(query: Curve, recordings: readonly Curve[], options: SearchOptions | undefined, runOptions: SearchRunOptions): Promise<(SubsequenceMatch[] | null)[]> {
    const run = checkRunOptions(runOptions, SEARCH_RUN_OPTION_NAMES) as SearchRunOptions;
    while (this.#starting.size > 0) await Promise.all(this.#starting);
    const { signal } = run;
    this.#checkLive(signal);
    checkedCurve(query, 'query');
    if (!Array.isArray(recordings))
      invalid(`recordings must be an array of curves (the curves to search the query in), got ${describeValue(recordings)}`);
    if (recordings.length === 0) invalid('recordings must hold at least one curve to search the query in, got an empty array');
    recordings.forEach((c, k) => checkedCurve(c, `recording ${k}`));
    const o = checkSearchOptions(options) as SearchOptions;
    // The cost model's estimate of each (query, recording k) DP weighs progress; it also checks
    // the alignment options' values here, before any worker is sent anything.
    const alignOptions = Object.fromEntries(Object.entries(o).filter(([k]) => ALIGN_OPTION_NAMES.includes(k))) as AlignOptions;
    const n = recordings.length;
    const pairs = new Int32Array(2 * n);
    for (let k = 0; k < n; ++k) pairs[2 * k + 1] = k + 1;
    // A bad query would fail every recording: it is checked here, once (the core's checks too).
    checkSearchCurve(query, 'query');
    const raw = await this.#raw();
    try {
      checked(raw, raw.validateCurve(query));
    } catch (e) {
      throw e instanceof LieshapeError ? new LieshapeError(e.kind, `query: ${e.message.replace(/^curve: /, '')}`) : e;
    }
    const cost = await this.#pairCosts([query, ...recordings], pairs, { ...alignOptions, aligned: false });
    this.#checkLive(signal);
    // With transferCurves each recording goes to one worker, in order; one whose arrays are sent
    // again later (the same curve given twice; the query, sent to every worker that joins) is
    // copied instead, as only the last use of an array can transfer it.
    const own = run.transferCurves === true ? lastUses(recordings, curveBuffers(query)) : recordings.map(() => false);

    return new Promise<(SubsequenceMatch[] | null)[]>((resolve, reject) => {
      const onAbort = () => {
        if (this.#job === job && !job.finished) this.#finish(job, signal!.reason);
      };
      const job: Job = {
        id: this.#nextJobId++,
        pairs,
        blockStart: Int32Array.from({ length: n + 1 }, (_, k) => k),
        cost,
        doneCost: 0,
        blocks: n,
        nextBlock: 0,
        doneBlocks: 0,
        donePairs: 0,
        distances: new Float64Array(0),
        started: now(),
        run,
        curves: [query],
        mirrored: 0,
        options: alignOptions,
        search: { query, recordings, options: o, own, matches: new Array<SubsequenceMatch[] | null>(n).fill(null), onError: run.onRecordingError },
        n,
        finished: false,
        resolve: () => {
          signal?.removeEventListener('abort', onAbort);
          resolve(job.search!.matches);
        },
        reject: (e) => {
          signal?.removeEventListener('abort', onAbort);
          reject(e);
        },
      };
      signal?.addEventListener('abort', onAbort, { once: true });
      this.#start(job, false);
    });
  }

  /**
   * Sends the job's curves to `slot` (transferring the caller's arrays when `own`), in chunks of
   * about CHUNK_BYTES, one per task, then lets it take blocks and calls `done`.
   */
  #sendJob(slot: Slot, job: Job, own = false, done?: () => void): void {
    if (job.search) {
      // The query (a copy each); the recordings go one per block (#dispatch).
      const query = copyCurve(job.search.query);
      slot.port.post({ type: 'searchJob', job: job.id, query, options: job.search.options }, curveBuffers(query));
      slot.job = job.id;
      this.#dispatch();
      done?.();
      return;
    }
    if (job.curves.some((c) => c.grid.byteLength === 0 && c.samples > 0)) {
      // The caller's arrays were transferred (transferCurves) and cannot be sent again.
      this.#finish(job, new LieshapeError('WorkerError', `pool worker ${slot.index + 1} was replaced during a computation with transferCurves: true; run it again`));
      return;
    }
    const chunks: Curve[][] = [[]];
    let bytes = 0;
    for (const c of job.curves) {
      const b = c.rotations.byteLength + c.grid.byteLength + (c.translations?.byteLength ?? 0);
      if (bytes > 0 && bytes + b > CHUNK_BYTES) {
        chunks.push([]);
        bytes = 0;
      }
      chunks[chunks.length - 1]!.push(c);
      bytes += b;
    }
    // Transferring the caller's arrays: a curve whose arrays are sent again later (lastUses) is
    // copied; within a chunk each buffer is listed once.
    const last = own ? lastUses(chunks.flat()) : [];
    let use = 0;
    const sendOwn = chunks.map((chunk) => chunk.map(() => own && last[use++]!));
    let k = 0;
    const step = () => {
      if (job.finished || !slot.alive || this.#slots[slot.index] !== slot) return;
      try {
        const copies = chunks[k]!.map((c, i) => (sendOwn[k]![i] ? checkedCurve(c, 'a curve') : copyCurve(c)));
        const transfer = [...new Set(copies.flatMap(curveBuffers))];
        const more = k + 1 < chunks.length;
        if (k === 0)
          slot.port.post({ type: 'job', job: job.id, curves: copies, mirrored: job.mirrored, options: job.options, collect: job.run.onPairError !== undefined, more }, transfer);
        else slot.port.post({ type: 'curves', job: job.id, curves: copies, more }, transfer);
        ++k;
      } catch (e) {
        // A curve the caller detached meanwhile (it was checked when the run started).
        this.#finish(job, e);
        return;
      }
      const more = k < chunks.length;
      if (more) {
        setTimeout(step, 0);
        return;
      }
      slot.job = job.id;
      this.#dispatch();
      done?.();
    };
    step();
  }

  /** Terminates the workers; a running computation is rejected. Idempotent. */
  async dispose(): Promise<void> {
    if (this.#disposed) return;
    this.#disposed = true;
    this.#costModule = null;
    const e = new LieshapeError('InvalidArgument', 'the DistancePool was disposed');
    if (this.#job && !this.#job.finished) this.#finish(this.#job, e);
    // A replacement still starting is terminated here or, if its worker is not spawned yet, when
    // it is (#replace checks #disposed).
    await Promise.all(this.#slots.map((s) => s.port.terminate()));
  }

  async [Symbol.asyncDispose](): Promise<void> {
    await this.dispose();
  }
}

/** Block boundaries: fixed `blockSize`, or blocks of about equal cost (1..32 pairs). */
function makeBlocks(cost: Float64Array, blockSize: number | undefined, workers: number): Int32Array {
  const total = cost.length - 1;
  const starts = [0];
  if (blockSize !== undefined) {
    for (let k = blockSize; k < total; k += blockSize) starts.push(k);
  } else {
    const budget = cost[total]! / (workers * 24);
    let k = 0;
    while (k < total) {
      let e = k + 1;
      while (e < total && e - k < 32 && cost[e + 1]! - cost[k]! <= budget) ++e;
      if (e < total) starts.push(e);
      k = e;
    }
  }
  starts.push(total);
  return Int32Array.from(starts);
}

function checkedCurve(c: Curve, what: string): Curve {
  if (c === null || typeof c !== 'object' || !(c.grid instanceof Float64Array) || !(c.rotations instanceof Float64Array)) {
    const inner = c !== null && typeof c === 'object' ? (c as { curve?: unknown }).curve : undefined;
    const got =
      inner !== null && typeof inner === 'object'
        ? `, got an object holding one in .curve (a labelled curve of syntheticCurveSet? pass its .curve)`
        : c !== null && typeof c === 'object' && !Array.isArray(c)
          ? `, got an object with fields ${Object.keys(c).join(', ') || '(none)'}`
          : `, got ${describeValue(c)}`;
    invalid(`${what} must be a curve object with Float64Array grid and rotations${got}`);
  }
  return attached(c, what);
}

/** Most workers a pool starts: each holds its own wasm instance (tens of MiB and more). */
export const MAX_POOL_SIZE = 256;

const RUN_OPTION_NAMES = ['signal', 'onProgress', 'blockSize', 'transferCurves', 'onPairError', 'mirrored'] as const satisfies readonly (keyof RunOptions)[];
const SEARCH_RUN_OPTION_NAMES = ['signal', 'onProgress', 'transferCurves', 'onRecordingError'] as const satisfies readonly (keyof SearchRunOptions)[];
const POOL_OPTION_NAMES = ['size', 'wasmModule', 'wasmBinary', 'wasmUrl', 'workerUrl'] as const satisfies readonly (keyof PoolOptions)[];

/** The run options, checked by name and type (a typo must not silently change what a run does). */
function checkRunOptions(run: RunOptions | SearchRunOptions | undefined, known: readonly string[]): RunOptions & SearchRunOptions {
  const o = checkOptions(run, known, 'pool run option') as RunOptions & SearchRunOptions;
  const fn = (name: 'onProgress' | 'onPairError' | 'onRecordingError') => {
    if (o[name] !== undefined && typeof o[name] !== 'function') invalid(`${name} must be a function, got ${describeValue(o[name])}`);
  };
  fn('onProgress');
  fn('onPairError');
  fn('onRecordingError');
  if (o.signal !== undefined && !(typeof AbortSignal !== 'undefined' && o.signal instanceof AbortSignal))
    invalid(`signal must be an AbortSignal (from an AbortController), got ${describeValue(o.signal)}`);
  if (o.transferCurves !== undefined && typeof o.transferCurves !== 'boolean')
    invalid(`transferCurves must be true or false, got ${describeValue(o.transferCurves)}`);
  if (o.blockSize !== undefined && (!Number.isInteger(o.blockSize) || o.blockSize < 1))
    invalid(`blockSize must be an integer >= 1, got ${describeValue(o.blockSize)}`);
  return o;
}

function checkPoolSize(size: unknown): number {
  if (typeof size !== 'number' || !Number.isInteger(size) || size < 1 || size > MAX_POOL_SIZE)
    invalid(
      `pool size must be an integer from 1 to ${MAX_POOL_SIZE} (each worker holds its own wasm instance), got ${describeValue(size)}`,
    );
  return size;
}

/** The arrays of a curve, to transfer. */
function curveBuffers(c: Curve): Transfer[] {
  const out = [c.grid.buffer as ArrayBuffer, c.rotations.buffer as ArrayBuffer];
  if (c.translations) out.push(c.translations.buffer as ArrayBuffer);
  return out;
}

/**
 * Whether each of `curves`, sent in this order and then `after`, may transfer its arrays: an array
 * can be transferred only once, with its last use (a curve given twice, curves that are views of
 * one buffer), so the earlier uses are copied.
 */
function lastUses(curves: readonly Curve[], after: readonly Transfer[] = []): boolean[] {
  const later = new Set<Transfer>(after);
  const out = curves.map(() => false);
  for (let k = curves.length - 1; k >= 0; --k) {
    const buffers = curveBuffers(curves[k]!);
    out[k] = buffers.every((b) => !later.has(b));
    buffers.forEach((b) => later.add(b));
  }
  return out;
}

/** A recording's failure, named by its index (the core names it 'recording'). */
function recordingError(index: number, kind: LieshapeErrorKind, message: string): RecordingError {
  const reason = message.startsWith('recording: ') ? message.slice('recording: '.length) : message;
  return { index, kind, message: `recording ${index}: ${reason}` };
}

/**
 * A copy with its own arrays and the optional fields the core reads (the duration `seconds` the
 * resolution policy uses; a search's `unitLength` and `rootFactor`), as given: the worker checks them.
 */
function copyCurve(c: Curve): Curve {
  checkedCurve(c, 'a curve');
  const { seconds, unitLength, rootFactor } = c;
  return {
    ...(seconds !== undefined ? { seconds } : {}),
    ...(unitLength !== undefined ? { unitLength } : {}),
    ...(rootFactor !== undefined ? { rootFactor } : {}),
    group: c.group,
    factors: c.factors,
    samples: c.samples,
    grid: c.grid.slice(),
    rotations: c.rotations.slice(),
    translations: c.translations instanceof Float64Array ? c.translations.slice() : null,
  };
}

/** Starts a pool of workers, each with its own wasm instance (the .wasm is compiled once, here). */
export async function createDistancePool(options: PoolOptions = {}): Promise<DistancePool> {
  const o = checkOptions(options, POOL_OPTION_NAMES, 'pool option') as PoolOptions;
  const size = checkPoolSize(o.size ?? Math.min(await defaultPoolSize(), MAX_POOL_SIZE));
  const workerUrl = o.workerUrl === undefined ? undefined : await resolveUrlOption(o.workerUrl, 'workerUrl', 'the pool worker script');
  const pool = DistancePool.create(await compileWasm({ wasmModule: o.wasmModule, wasmBinary: o.wasmBinary, wasmUrl: o.wasmUrl }), workerUrl);
  await pool.start(size);
  return pool;
}

/** Computes one matrix with a temporary pool (started and disposed here). */
export async function distanceMatrixParallel(
  curves: readonly Curve[],
  options?: AlignOptions,
  run: RunOptions & PoolOptions = {},
): Promise<Float64Array> {
  const { size, wasmModule, wasmBinary, wasmUrl, workerUrl, ...rest } = checkRunOptions(run, [...RUN_OPTION_NAMES, ...POOL_OPTION_NAMES]) as RunOptions & PoolOptions;
  const poolOptions = Object.fromEntries(Object.entries({ size, wasmModule, wasmBinary, wasmUrl, workerUrl }).filter(([, v]) => v !== undefined));
  const pool = await createDistancePool(poolOptions as PoolOptions);
  try {
    return await pool.distanceMatrix(curves, options, rest);
  } finally {
    await pool.dispose();
  }
}
