// The page's side of the compute workers: promise-based calls by method name, several workers
// (worker 0 holds the parsed clips; stateless work such as log-signatures is spread over all).
import type { PresetInfo, PresetName } from 'lieshape';
import { pageAdvice } from '../common/page_advice';
import type { Request, Response, WireError } from './protocol';

/** An error from a worker, with the file / line / field of a parse error. */
export class ComputeError extends Error {
  override name = 'ComputeError';
  readonly kind: string;
  readonly file?: string;
  readonly line?: number;
  readonly field?: string;
  constructor(w: WireError) {
    super(w.message);
    this.kind = w.kind;
    if (w.file !== undefined) this.file = w.file;
    if (w.line !== undefined) this.line = w.line;
    if (w.field !== undefined) this.field = w.field;
  }
}

interface Pending {
  resolve: (v: unknown) => void;
  reject: (e: unknown) => void;
}

/** Restarts of one worker after which the page stops trying (a worker that cannot even load). */
const MAX_RESTARTS = 5;

class Channel {
  worker!: Worker;
  readonly pending = new Map<number, Pending>();
  busy = 0;
  restarts = 0;
  /** Set when the worker could not be kept running; every call fails with it. */
  failed: ComputeError | null = null;

  constructor(
    readonly index: number,
    readonly onRestart: (index: number, reason: string) => void,
  ) {
    this.#start();
  }

  #start(): void {
    const w = new Worker(new URL('./app.worker.ts', import.meta.url), { type: 'module', name: 'lieshape-app' });
    this.worker = w;
    w.onmessage = (ev: MessageEvent<Response>) => {
      if (w !== this.worker) return;
      const m = ev.data;
      const p = this.pending.get(m.id);
      if (p) {
        this.pending.delete(m.id);
        this.busy--;
        if (m.ok) p.resolve(m.value);
        else p.reject(new ComputeError(m.error));
      }
      if (!m.ok && m.fatal) this.restart(m.error.message);
    };
    w.onerror = (ev) => {
      ev.preventDefault();
      if (w === this.worker) this.restart(ev.message || 'it could not be loaded');
    };
  }

  /**
   * Replaces the worker (it died, trapped or ran out of memory): calls in flight fail with a
   * message naming it, and `onRestart` lets the page reload the clips the worker held.
   */
  restart(reason: string): void {
    const old = this.worker;
    old.onmessage = null;
    old.onerror = null;
    old.terminate();
    const giveUp = ++this.restarts > MAX_RESTARTS;
    const error = new ComputeError({
      kind: 'WorkerError',
      message: giveUp
        ? `compute worker ${this.index + 1} keeps failing (${reason}); reload the page`
        : `compute worker ${this.index + 1} stopped (${reason}); it was restarted and its motions reloaded: run it again`,
    });
    for (const p of this.pending.values()) p.reject(error);
    this.pending.clear();
    this.busy = 0;
    if (giveUp) {
      this.failed = error;
      return;
    }
    this.#start();
    this.onRestart(this.index, reason);
  }
}

let nextId = 1;

/** Dispatched by {@link ComputeClient} when a worker was replaced (`detail`: its index and why). */
export type RestartEvent = CustomEvent<{ worker: number; reason: string }>;

export class ComputeClient extends EventTarget {
  readonly #channels: Channel[];

  constructor(workers = 2) {
    super();
    const onRestart = (worker: number, reason: string) =>
      this.dispatchEvent(new CustomEvent('restart', { detail: { worker, reason } }));
    this.#channels = Array.from({ length: Math.max(1, workers) }, (_, k) => new Channel(k, onRestart));
  }

  /** Workers replaced so far (all workers). */
  get restarts(): number {
    return this.#channels.reduce((n, c) => n + c.restarts, 0);
  }

  get size(): number {
    return this.#channels.length;
  }

  /** Calls `method` in worker `worker` (default 0: the one holding the clips). */
  call<T>(method: string, args: unknown[] = [], options: { worker?: number; transfer?: Transferable[] } = {}): Promise<T> {
    const ch = this.#channels[options.worker ?? 0]!;
    const id = nextId++;
    if (ch.failed) return Promise.reject(ch.failed);
    return new Promise<T>((resolve, reject) => {
      ch.pending.set(id, { resolve: resolve as (v: unknown) => void, reject });
      ch.busy++;
      ch.worker.postMessage({ id, method, args } satisfies Request, options.transfer ?? []);
    });
  }

  /** The index of the worker with the fewest calls in flight. */
  leastBusy(): number {
    let best = 0;
    this.#channels.forEach((c, i) => {
      if (c.busy < this.#channels[best]!.busy) best = i;
    });
    return best;
  }

  /**
   * Runs `count` independent tasks over all workers, at most one in flight per worker; stops
   * dispatching when `signal` aborts (in-flight results are dropped) and rejects with its reason.
   */
  async map<T>(
    count: number,
    task: (index: number, worker: number) => Promise<T>,
    options: { signal?: AbortSignal; onDone?: (done: number) => void } = {},
  ): Promise<T[]> {
    const out = new Array<T>(count);
    let next = 0;
    let done = 0;
    const { signal } = options;
    const lane = async (w: number) => {
      while (next < count) {
        if (signal?.aborted) throw signal.reason;
        const i = next++;
        out[i] = await task(i, w);
        if (signal?.aborted) throw signal.reason;
        options.onDone?.(++done);
      }
    };
    await Promise.all(this.#channels.map((_, w) => lane(w)));
    return out;
  }
}

/**
 * One call of `method` per worker for the items it holds (args built from their indices into
 * `items`); the results, one per item, in the order given.
 */
async function callPerWorker<R>(
  client: ComputeClient,
  items: readonly { worker: number }[],
  method: string,
  args: (indices: number[]) => unknown[],
): Promise<R[]> {
  const out = new Array<R>(items.length);
  const byWorker = new Map<number, number[]>();
  items.forEach((it, k) => byWorker.set(it.worker, [...(byWorker.get(it.worker) ?? []), k]));
  await Promise.all(
    [...byWorker].map(async ([w, ks]) => {
      const results = await client.call<R[]>(method, args(ks), { worker: w });
      ks.forEach((k, i) => (out[k] = results[i]!));
    }),
  );
  return out;
}

/** Curves of clips that may live in different workers, in the order given. */
export function clipCurves<C>(
  client: ComputeClient,
  items: readonly { id: number; start: number; end: number; worker: number }[],
  curveOptions: object,
): Promise<C[]> {
  return callPerWorker<C>(client, items, 'curves', (ks) => [ks.map((k) => ({ id: items[k]!.id, start: items[k]!.start, end: items[k]!.end })), curveOptions]);
}

/**
 * Which of `wanted` (canonical joint names) every motion's skeleton has, as `lieshape distances
 * --joints available` picks them (Lieshape.commonJoints): BVH rigs of other tools lack some (LAFAN1, Mixamo and Bandai
 * rigs have no upperneck), and a curve over all of them refused every such file, failing the run.
 * `missing` maps each joint left out to the names of the motions without it. With `mirror`
 * (mirror-invariant curves swap left and right) a joint whose partner is left out goes too, and
 * `unpaired` maps it to that partner.
 */
export async function commonJoints(
  client: ComputeClient,
  items: readonly { id: number; name: string; worker: number }[],
  wanted: readonly string[],
  mirror = false,
): Promise<{ kept: string[]; missing: Map<string, string[]>; unpaired: Map<string, string> }> {
  const lists = await callPerWorker<string[]>(client, items, 'mappedJoints', (ks) => [ks.map((k) => items[k]!.id)]);
  const { kept, partners } = await client.call<{ kept: string[]; partners: string[] }>('commonJoints', [lists, wanted, mirror]);
  const has = lists.map((l) => new Set(l));
  const missing = new Map<string, string[]>();
  for (const j of wanted) {
    const without = items.filter((_, k) => !has[k]!.has(j)).map((it) => it.name);
    if (without.length > 0) missing.set(j, without);
  }
  const unpaired = new Map<string, string>();
  wanted.forEach((j, k) => {
    if (!missing.has(j) && !kept.includes(j)) unpaired.set(j, partners[k]!);
  });
  return { kept, missing, unpaired };
}

/**
 * `curve` over the joints of `wanted` that every item has (commonJoints), and a note's "the K of
 * the N joints ...; left out: ..." parts; `curve` itself (note null) when all have all of them or
 * none share any (the core then names what is missing).
 */
export async function overCommonJoints<C extends object>(
  client: ComputeClient,
  items: readonly { id: number; name: string; worker: number }[],
  curve: C,
  wanted: readonly string[],
  mirror = false,
): Promise<{ curve: C | (C & { joints: string[] }); note: { kept: number; wanted: number; bothSides: boolean; leftOut: string } | null }> {
  if (wanted.length === 0) return { curve, note: null };
  const { kept, missing, unpaired } = await commonJoints(client, items, wanted, mirror);
  if (missing.size === 0 || kept.length === 0) return { curve, note: null };
  return {
    curve: { ...curve, joints: kept },
    note: { kept: kept.length, wanted: wanted.length, bothSides: unpaired.size > 0, leftOut: describeMissingJoints(missing, unpaired) },
  };
}

/**
 * A preset's curve (`options.preset`), or a curve of the thesis's 21 joints (`joints: 'thesis'`:
 * the SE(3) poses, the mean's rotations), over those of its joints that every item has
 * (overCommonJoints); any other curve as it is.
 */
export async function overPresetJoints<C extends { preset?: PresetName; joints?: 'thesis' | string[] }>(
  client: ComputeClient,
  items: readonly { id: number; name: string; worker: number }[],
  options: C,
  purpose: 'dp' | 'logsig',
  mirror = false,
): ReturnType<typeof overCommonJoints<C>> {
  // The default preset's DP joints are the thesis's 21 (cpp/mocap/motion_curve.cpp), in order.
  const preset = options.preset ?? (options.joints === 'thesis' ? 'default' : undefined);
  if (preset === undefined) return { curve: options, note: null };
  const wanted = (await client.call<PresetInfo>('presetInfo', [preset]))[options.preset ? purpose : 'dp'].joints;
  return overCommonJoints(client, items, options, wanted, mirror);
}

/** The joints commonJoints left out, for a note: why each is missing. */
export function describeMissingJoints(missing: ReadonlyMap<string, readonly string[]>, unpaired: ReadonlyMap<string, string> = new Map()): string {
  return [
    ...[...missing].map(([j, names]) => `${j} (missing from ${names.slice(0, 3).join(', ')}${names.length > 3 ? ` and ${names.length - 3} more` : ''})`),
    ...[...unpaired].map(([j, partner]) => `${j} (its mirror partner ${partner} is left out)`),
  ].join('; ');
}

/**
 * "file, line N: message" for display (the core's message already names file and line), with its
 * CLI / npm advice put as what to do in this page (pageAdvice).
 */
export function describeError(e: unknown): string {
  return pageAdvice(e instanceof Error ? e.message : String(e));
}
