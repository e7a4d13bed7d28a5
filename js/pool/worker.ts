/**
 * The pool worker: one wasm instance, the curves of the current job in a CurveSet, and blocks of
 * pairs computed on request. Runs as a Web Worker (module) or a Node worker_threads worker. @internal
 * @module
 */
import { LieshapeError } from '../errors.js';
import { type CurveSet, type Lieshape, createLieshape } from '../lieshape.js';
import { isNode } from '../loader.js';
import type { Curve } from '../curve.js';
import type { AlignOptions } from '../options.js';
import type { RawError } from '../raw.js';
import type { SearchOptions } from '../search.js';
import type { FromWorker, ToWorker } from './protocol.js';

// Hidden from bundlers: this import only ever runs under Node.
const nodeWorkerThreads = 'node:worker_threads';

type Post = (m: FromWorker, transfer?: Transferable[]) => void;

function toRawError(e: unknown): RawError {
  if (e instanceof LieshapeError) {
    const out: RawError = { kind: e.kind, message: e.message };
    if (e.file !== undefined) out.file = e.file;
    if (e.line !== undefined) out.line = e.line;
    if (e.field !== undefined) out.field = e.field;
    return out;
  }
  return { kind: 'WorkerError', message: e instanceof Error ? e.message : String(e) };
}

/**
 * Whether this instance should be replaced after `e`: out of memory (the heap stays at its peak)
 * or anything that is not a LieshapeError (a trap such as WebAssembly.RuntimeError leaves the
 * instance in an unknown state).
 */
function mustRecycle(e: unknown): boolean {
  return !(e instanceof LieshapeError) || e.kind === 'OutOfMemory' || e.kind === 'unknown';
}

function serve(post: Post): (m: ToWorker) => void {
  let lieshape: Promise<Lieshape> | undefined;
  const jobs = new Map<number, { set: CurveSet | null; error: RawError | null; options: AlignOptions; collect: boolean }>();
  const searches = new Map<number, { query: Curve; options: SearchOptions }>();
  const incoming = new Map<number, { curves: Curve[]; mirrored: number; options: AlignOptions; collect: boolean }>();
  // Messages are handled strictly in order (an init's instantiation is awaited by later messages).
  let queue: Promise<void> = Promise.resolve();
  const handle = async (m: ToWorker): Promise<void> => {
    switch (m.type) {
      case 'init':
        lieshape = createLieshape({ wasmModule: m.wasmModule });
        try {
          await lieshape;
          post({ type: 'ready' });
        } catch (e) {
          post({ type: 'initError', error: toRawError(e) });
        }
        return;
      case 'job':
      case 'curves': {
        // The curves arrive in chunks; the set is built from all of them.
        if (m.type === 'job') incoming.set(m.job, { curves: [], mirrored: m.mirrored, options: m.options, collect: m.collect });
        const pending = incoming.get(m.job);
        if (!pending) return;
        pending.curves.push(...m.curves);
        if (m.more) return;
        incoming.delete(m.job);
        const ls = await lieshape!;
        try {
          const n = pending.curves.length - pending.mirrored;
          const set = pending.mirrored > 0 ? ls.curveSet(pending.curves.slice(0, n), { mirrored: pending.curves.slice(n) }) : ls.curveSet(pending.curves);
          jobs.set(m.job, { set, error: null, options: pending.options, collect: pending.collect });
        } catch (e) {
          jobs.set(m.job, { set: null, error: toRawError(e), options: pending.options, collect: pending.collect });
        }
        return;
      }
      case 'block': {
        const job = jobs.get(m.job);
        if (!job) return; // ended (cancelled) meanwhile
        if (job.error) {
          post({ type: 'error', job: m.job, block: m.block, error: job.error });
          return;
        }
        try {
          if (job.collect) {
            const { distances, errors } = job.set!.alignPairsReport(m.pairs, job.options);
            const recycle = errors.some((e) => e.kind === 'OutOfMemory');
            post({ type: 'result', job: m.job, block: m.block, distances, errors, ...(recycle ? { recycle } : {}) }, [distances.buffer]);
          } else {
            const distances = job.set!.alignPairs(m.pairs, job.options);
            post({ type: 'result', job: m.job, block: m.block, distances }, [distances.buffer]);
          }
        } catch (e) {
          post({ type: 'error', job: m.job, block: m.block, error: toRawError(e), ...(mustRecycle(e) ? { recycle: true as const } : {}) });
        }
        return;
      }
      case 'searchJob':
        searches.set(m.job, { query: m.query, options: m.options });
        return;
      case 'recording': {
        const job = searches.get(m.job);
        if (!job) return; // ended (cancelled) meanwhile
        const ls = await lieshape!;
        try {
          const matches = ls.searchSubsequence(job.query, m.recording, job.options);
          const transfer = matches.flatMap((x) => [x.grid.buffer, x.phi.buffer]);
          post({ type: 'matches', job: m.job, block: m.block, matches }, transfer);
        } catch (e) {
          post({ type: 'error', job: m.job, block: m.block, error: toRawError(e), ...(mustRecycle(e) ? { recycle: true as const } : {}) });
        }
        return;
      }
      case 'crash':
        // Uncaught, so the worker dies. A microtask, not a timer: it runs in order with the
        // messages queued before and after it, where a timer waited for the whole queue (the
        // blocks already sent) and the crash could come after the run had finished.
        queueMicrotask(() => {
          throw new Error('crash requested by the pool (test hook)');
        });
        return;
      case 'end':
        searches.delete(m.job);
        incoming.delete(m.job);
        jobs.get(m.job)?.set?.dispose();
        jobs.delete(m.job);
        return;
    }
  };
  return (m) => {
    queue = queue.then(() => handle(m));
  };
}

if (isNode) {
  const { parentPort } = (await import(/* webpackIgnore: true */ /* @vite-ignore */ nodeWorkerThreads)) as typeof import('node:worker_threads');
  const onMessage = serve((m, transfer) => parentPort!.postMessage(m, transfer as import('node:worker_threads').TransferListItem[] | undefined));
  parentPort!.on('message', onMessage);
} else {
  const scope = globalThis as unknown as {
    postMessage(m: unknown, transfer: Transferable[]): void;
    onmessage: ((ev: MessageEvent<ToWorker>) => void) | null;
  };
  const onMessage = serve((m, transfer) => scope.postMessage(m, transfer ?? []));
  scope.onmessage = (ev) => onMessage(ev.data);
}
