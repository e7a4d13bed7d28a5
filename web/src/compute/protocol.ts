// Messages between the page and its compute workers (web/src/compute/app.worker.ts).
// Everything heavy (parsing, forward kinematics, curves, log-signatures, chapter-5 analysis,
// single alignments) runs there; distance matrices run in the package's DistancePool.

/** An error as it crosses the worker boundary (LieshapeError fields). */
export interface WireError {
  kind: string;
  message: string;
  file?: string;
  line?: number;
  field?: string;
}

export type Request = { id: number; method: string; args: unknown[] };
/**
 * `fatal`: the worker's wasm instance cannot be trusted any more (out of memory: a wasm heap never
 * shrinks; a trap) and the page replaces the worker after this reply.
 */
export type Response = { id: number; ok: true; value: unknown } | { id: number; ok: false; error: WireError; fatal?: true };
