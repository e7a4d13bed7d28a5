/**
 * One worker API over Web Workers (browsers) and worker_threads (Node). @internal
 * @module
 */
import { isNode } from '../loader.js';
import type { FromWorker, ToWorker } from './protocol.js';

/** What postMessage can transfer here (typed-array buffers; a compiled wasm module is cloned). */
export type Transfer = ArrayBuffer;

export interface WorkerPort {
  post(message: ToWorker, transfer?: Transfer[]): void;
  /** Called for each message; `fail` when the worker dies or cannot load. */
  listen(onMessage: (m: FromWorker) => void, fail: (e: Error) => void): void;
  terminate(): Promise<void>;
  /** Node: whether the worker keeps the process alive (worker.ref/unref); browsers: no effect. */
  keepAlive(on: boolean): void;
}

// Hidden from bundlers (/* webpackIgnore */, /* @vite-ignore */ and names from variables): these
// imports and the worker file of the Node branch only ever run under Node.
const nodeWorkerThreads = 'node:worker_threads';
const nodeOs = 'node:os';
const workerFile = './worker.js';

/**
 * Where dist/pool/worker.js is (for Node's worker_threads and for error messages): the name from
 * a variable, not a literal, so that bundlers (webpack 5) do not take it for an asset and emit
 * the raw worker.js (an ES module with top-level await, which webpack's minimizer then fails to
 * parse as a script). The browser branch of spawnWorker keeps its literal for them. @internal
 */
export function defaultWorkerLocation(): URL {
  return new URL(/* webpackIgnore: true */ workerFile, import.meta.url);
}

/**
 * Starts one pool worker: dist/pool/worker.js next to this file, or the script at `workerUrl`
 * (the pool's `workerUrl` option, for bundlers that do not follow `new URL(..., import.meta.url)`).
 * A worker that cannot be started at all fails through `listen`'s `fail`, or throws here.
 */
export async function spawnWorker(workerUrl?: URL): Promise<WorkerPort> {
  if (isNode) {
    const { Worker } = (await import(/* webpackIgnore: true */ /* @vite-ignore */ nodeWorkerThreads)) as typeof import('node:worker_threads');
    const w = new Worker(workerUrl ?? defaultWorkerLocation());
    return {
      post: (m, transfer) => w.postMessage(m, transfer as import('node:worker_threads').TransferListItem[] | undefined),
      listen(onMessage, fail) {
        w.on('message', onMessage);
        w.on('error', (e: Error) => fail(e));
        w.on('exit', (code: number) => fail(new Error(`lieshape pool worker exited (code ${code})`)));
      },
      terminate: async () => {
        w.removeAllListeners('exit');
        await w.terminate();
      },
      keepAlive: (on) => (on ? w.ref() : w.unref()),
    };
  }
  // The literal `new Worker(new URL(..., import.meta.url), { type: 'module' })` lets bundlers
  // (Vite, webpack 5) find and ship the worker.
  const w = workerUrl ? new Worker(workerUrl, { type: 'module' }) : new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
  return {
    post: (m, transfer) => w.postMessage(m, (transfer ?? []) as Transferable[]),
    listen(onMessage, fail) {
      w.onmessage = (ev: MessageEvent<FromWorker>) => onMessage(ev.data);
      w.onerror = (ev: ErrorEvent) => {
        ev.preventDefault();
        fail(new Error(ev.message || 'the script could not be loaded (not found, not a JavaScript module, or refused by the Content-Security-Policy)'));
      };
      w.onmessageerror = () => fail(new Error('lieshape pool worker: a message could not be deserialised'));
    },
    terminate: async () => w.terminate(),
    keepAlive: () => {},
  };
}

/** The number of logical CPUs: os.availableParallelism() in Node, navigator.hardwareConcurrency in browsers. */
export async function defaultPoolSize(): Promise<number> {
  if (isNode) {
    const os = (await import(/* webpackIgnore: true */ /* @vite-ignore */ nodeOs)) as typeof import('node:os');
    return Math.max(1, typeof os.availableParallelism === 'function' ? os.availableParallelism() : os.cpus().length);
  }
  const n = typeof navigator !== 'undefined' ? navigator.hardwareConcurrency : undefined;
  return Math.max(1, n ?? 4);
}
