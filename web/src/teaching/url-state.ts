// The teaching page's settings in the URL fragment (#group=SO3&shape=1&...), so that a lecturer
// can share or bookmark a setting. Only known keys are read, as own properties (a key such as
// "toString" or "__proto__" is a value like any other, never an inherited member). A value that
// cannot be used falls back to the section's default and is named in the page's note (#url-notes,
// main.ts), never silently and never by leaving a section empty.
import { el } from '../common/dom';

export type UrlState = Readonly<Record<string, string>>;

export function readState(): UrlState {
  const out: Record<string, string> = Object.create(null) as Record<string, string>;
  for (const [k, v] of new URLSearchParams(location.hash.replace(/^#/, ''))) out[k] = v;
  return out;
}

/** The fragment's own value for `key` (undefined when absent). */
export function own(state: UrlState, key: string): string | undefined {
  return Object.prototype.hasOwnProperty.call(state, key) ? state[key] : undefined;
}

/** Names a fragment value that could not be used and the default used instead (#url-notes). */
export function noteBadValue(key: string, value: string, fallback: string | number): void {
  const box = document.getElementById('url-notes');
  if (!box) return;
  box.hidden = false;
  box.querySelector('ul')?.append(el('li', { 'data-key': key, text: `${key} = “${value}” is not a valid value; the default ${key} = ${fallback} is used instead.` }));
}

/** A whole number from the fragment in [min, max], else `fallback` (noted when a value was given). */
export function urlInt(state: UrlState, key: string, min: number, max: number, fallback: number): number {
  const v = own(state, key);
  if (v === undefined) return fallback;
  const n = Number(v.trim());
  if (/^[+-]?\d+$/.test(v.trim()) && n >= min && n <= max) return n;
  noteBadValue(key, v, fallback);
  return fallback;
}

/** One of `allowed` from the fragment, else `fallback` (noted when a value was given). */
export function urlChoice(state: UrlState, key: string, allowed: readonly string[], fallback: string): string {
  const v = own(state, key);
  if (v === undefined) return fallback;
  if (allowed.includes(v)) return v;
  noteBadValue(key, v, fallback);
  return fallback;
}

/** Sets `values` in the fragment, keeping the other sections' keys (no history entry per change). */
export function writeState(values: Record<string, string | number>): void {
  const p = new URLSearchParams(location.hash.replace(/^#/, ''));
  for (const [k, v] of Object.entries(values)) p.set(k, String(v));
  history.replaceState(null, '', `#${p.toString()}`);
}

/**
 * Restores a select from the fragment's `key` only to one of its own options; an unknown value
 * keeps the default, and is noted.
 */
export function restoreSelect(select: HTMLSelectElement, state: UrlState, key: string): void {
  const v = own(state, key);
  if (v === undefined) return;
  if (Array.from(select.options).some((o) => o.value === v)) select.value = v;
  else noteBadValue(key, v, select.value);
}
