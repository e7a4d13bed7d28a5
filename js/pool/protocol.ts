/**
 * Messages between the pool (main thread) and its workers. @internal
 * @module
 */
import type { Curve } from '../curve.js';
import type { AlignOptions } from '../options.js';
import type { CompiledWasm } from '../loader.js';
import type { RawError } from '../raw.js';
import type { PairError } from '../results.js';
import type { SearchOptions, SubsequenceMatch } from '../search.js';

export type ToWorker =
  | { type: 'init'; wasmModule: CompiledWasm }
  /**
   * `more`: further curves follow in 'curves' messages; the last one has `more` false. The last
   * `mirrored` curves of all are the mirrors of the others (CurveSetOptions.mirrored).
   */
  | { type: 'job'; job: number; curves: Curve[]; mirrored: number; options: AlignOptions; collect: boolean; more: boolean }
  | { type: 'curves'; job: number; curves: Curve[]; more: boolean }
  | { type: 'block'; job: number; block: number; pairs: Int32Array }
  /** A subsequence search: the query (each worker's copy), then one 'recording' per block. */
  | { type: 'searchJob'; job: number; query: Curve; options: SearchOptions }
  | { type: 'recording'; job: number; block: number; recording: Curve }
  | { type: 'end'; job: number }
  /** Test hook: the worker throws an uncaught error (Node: the worker dies; browsers: onerror). */
  | { type: 'crash' };

export type FromWorker =
  | { type: 'ready' }
  | { type: 'initError'; error: RawError }
  /**
   * `recycle`: the block ran out of wasm memory (or the instance trapped); the heap of a wasm
   * instance never shrinks, so the pool replaces this worker to give the memory back.
   */
  | { type: 'result'; job: number; block: number; distances: Float64Array; errors?: PairError[]; recycle?: true }
  /** The search of recording `block` (what Lieshape.searchSubsequence returned there). */
  | { type: 'matches'; job: number; block: number; matches: SubsequenceMatch[] }
  | { type: 'error'; job: number; block: number; error: RawError; recycle?: true };
