/**
 * Errors thrown by lieshape.
 * @module
 */
/**
 * An error as the binding layer records it (the C++ exception class and what()).
 * @internal
 */
export interface RawError {
  kind: string;
  message: string;
  file?: string;
  line?: number;
  field?: string;
}

/** The C++ exception class an error came from, or a JS-side check ("InvalidArgument"). */
export type LieshapeErrorKind =
  | 'InvalidArgument'
  | 'DimensionMismatch'
  | 'ResourceLimit'
  | 'ParseError'
  | 'Error'
  | 'OutOfMemory'
  | 'std::exception'
  | 'unknown'
  | 'WorkerError'
  /** The .wasm could not be fetched, read, compiled or instantiated (the message names where from). */
  | 'LoadError';

/**
 * An error reported by the C++ core (its message is the C++ `what()`, naming the offending index,
 * file, line or field) or by the argument checks of this package. The wasm module stays usable
 * after it.
 */
export class LieshapeError extends Error {
  override name = 'LieshapeError';
  /** Which kind of problem (the C++ exception class). */
  readonly kind: LieshapeErrorKind;
  /** For `ParseError`: the file name given to the parser. */
  declare readonly file?: string;
  /** For `ParseError`: the 1-based line (0 when not tied to a line). */
  declare readonly line?: number;
  /** For `ParseError`: the field or column, e.g. "column 3". */
  declare readonly field?: string;

  constructor(kind: LieshapeErrorKind, message: string, details: { file?: string; line?: number; field?: string } = {}) {
    super(message);
    this.kind = kind;
    if (details.file !== undefined) this.file = details.file;
    if (details.line !== undefined) this.line = details.line;
    if (details.field !== undefined) this.field = details.field;
  }

  /** @internal */
  static fromRaw(e: RawError): LieshapeError {
    return new LieshapeError(e.kind as LieshapeErrorKind, e.message, e);
  }
}

/**
 * A wrong value as an error message shows it: a string quoted as one (`the string '3'`, which
 * `String()` would print as the number 3), `null`, `NaN`, `an array`, a typed array by its class
 * (`a Float32Array`), another object by its class. Every "got ..." of the argument checks uses it.
 * @internal
 */
export function describeValue(v: unknown): string {
  if (typeof v === 'string') return v === '' ? 'an empty string' : `the string '${v.length > 40 ? `${v.slice(0, 40)}...` : v}'`;
  if (v === null || v === undefined) return String(v);
  if (Array.isArray(v)) return 'an array';
  if (typeof v === 'function') return 'a function';
  if (typeof v === 'bigint') return `the bigint ${v}n`;
  if (typeof v === 'symbol') return `the symbol ${v.description ?? ''}`.trimEnd();
  if (typeof v === 'object') {
    const name = (v as { constructor?: { name?: unknown } }).constructor?.name;
    if (typeof name !== 'string' || name === '' || name === 'Object') return 'an object';
    return ArrayBuffer.isView(v) || v instanceof ArrayBuffer ? `${/^[AEIO]/.test(name) ? 'an' : 'a'} ${name}` : `an object (${name})`;
  }
  return String(v);
}

/** Throws an InvalidArgument LieshapeError. @internal */
export function invalid(message: string): never {
  throw new LieshapeError('InvalidArgument', message);
}

/**
 * Checks the result of a raw call: `undefined` means the C++ side recorded an error.
 * @internal
 */
export function checked<T>(raw: { takeError(): RawError | null }, result: T | undefined): T {
  if (result !== undefined) return result;
  const e = raw.takeError();
  if (e) throw LieshapeError.fromRaw(e);
  throw new LieshapeError('unknown', 'internal error: a wasm call returned no result and reported no error');
}
