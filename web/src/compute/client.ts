// The page's side of the compute workers: promise-based calls by method name, several workers
// (worker 0 holds the parsed clips; stateless work such as log-signatures is spread over all).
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

class Channel {
  readonly worker: Worker;
  readonly pending = new Map<number, Pending>();
  busy = 0;
  constructor() {
    this.worker = new Worker(new URL('./app.worker.ts', import.meta.url), { type: 'module', name: 'lieshape-app' });
    this.worker.onmessage = (ev: MessageEvent<Response>) => {
      const m = ev.data;
      const p = this.pending.get(m.id);
      if (!p) return;
      this.pending.delete(m.id);
      this.busy--;
      if (m.ok) p.resolve(m.value);
      else p.reject(new ComputeError(m.error));
    };
    this.worker.onerror = (ev) => {
      ev.preventDefault();
      const e = new ComputeError({ kind: 'WorkerError', message: `compute worker failed: ${ev.message || 'could not load'}` });
      for (const p of this.pending.values()) p.reject(e);
      this.pending.clear();
    };
  }
}

let nextId = 1;

export class ComputeClient {
  readonly #channels: Channel[];

  constructor(workers = 2) {
    this.#channels = Array.from({ length: Math.max(1, workers) }, () => new Channel());
  }

  get size(): number {
    return this.#channels.length;
  }

  /** Calls `method` in worker `worker` (default 0: the one holding the clips). */
  call<T>(method: string, args: unknown[] = [], options: { worker?: number; transfer?: Transferable[] } = {}): Promise<T> {
    const ch = this.#channels[options.worker ?? 0]!;
    const id = nextId++;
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

/** Curves of clips that may live in different workers, in the order given. */
export async function clipCurves<C>(
  client: ComputeClient,
  items: readonly { id: number; start: number; end: number; worker: number }[],
  curveOptions: object,
): Promise<C[]> {
  const out = new Array<C>(items.length);
  const byWorker = new Map<number, number[]>();
  items.forEach((it, k) => byWorker.set(it.worker, [...(byWorker.get(it.worker) ?? []), k]));
  await Promise.all(
    [...byWorker].map(async ([w, ks]) => {
      const cs = await client.call<C[]>('curves', [ks.map((k) => ({ id: items[k]!.id, start: items[k]!.start, end: items[k]!.end })), curveOptions], { worker: w });
      ks.forEach((k, i) => (out[k] = cs[i]!));
    }),
  );
  return out;
}

/** "file, line N: message" for display (the core's message already names file and line). */
export function describeError(e: unknown): string {
  if (e instanceof ComputeError) return e.message;
  if (e instanceof Error) return e.message;
  return String(e);
}
