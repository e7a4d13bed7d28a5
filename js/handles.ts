/**
 * The lifetime of the handle classes ({@link Lieshape}, {@link CurveSet}, {@link MocapClip},
 * {@link DistancePool}): only the package's factories construct them, and a handle refuses to
 * run once the instance it came from was disposed. @internal
 * @module
 */
import { LieshapeError } from './errors.js';

/** What the factories pass to the (private) constructors; plain JS `new X()` lacks it. @internal */
export const CONSTRUCT: unique symbol = Symbol('lieshape: constructed by a factory');

/**
 * Throws when a handle class is constructed directly (`new Lieshape()` from plain JS, where the
 * private constructor is not enforced) rather than by `factory`. @internal
 */
export function checkConstruct(token: unknown, className: string, factory: string): void {
  if (token !== CONSTRUCT)
    throw new LieshapeError('InvalidArgument', `new ${className}() is not supported: create a ${className} with ${factory}`);
}

/** The raw modules of disposed Lieshape instances. */
const retired = new WeakSet<object>();

/** Marks an instance's raw module as disposed: the handles made from it throw from now on. @internal */
export function retire(raw: object): void {
  retired.add(raw);
}

/** Throws when `raw` belongs to a disposed Lieshape instance; `what` names the handle. @internal */
export function checkOwnerLive(raw: object, what: string): void {
  if (retired.has(raw))
    throw new LieshapeError(
      'InvalidArgument',
      `this ${what} belongs to a Lieshape instance that has been disposed: dispose its handles before the instance, or create them again from a live instance (createLieshape())`,
    );
}

/**
 * Makes every method of `handle` (those of its class's prototype) work when called detached, as
 * plain JS does with `curves.map(ls.validateCurve)` or `const { align } = ls`: each becomes a
 * non-enumerable own property bound to `handle`. Getters are left alone. @internal
 */
export function bindMethods(handle: object): void {
  const proto = Object.getPrototypeOf(handle) as object;
  for (const name of Object.getOwnPropertyNames(proto)) {
    if (name === 'constructor') continue;
    const d = Object.getOwnPropertyDescriptor(proto, name);
    if (d === undefined || typeof d.value !== 'function') continue;
    Object.defineProperty(handle, name, { value: (d.value as (...args: unknown[]) => unknown).bind(handle), writable: true, configurable: true, enumerable: false });
  }
}
