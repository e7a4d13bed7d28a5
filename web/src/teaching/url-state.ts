// The teaching page's settings in the URL fragment (#group=SO3&shape=1&...), so that a lecturer
// can share or bookmark a setting. Only known keys are read; values are checked where they are used.
export function readState(): Record<string, string> {
  const out: Record<string, string> = {};
  for (const [k, v] of new URLSearchParams(location.hash.replace(/^#/, ''))) out[k] = v;
  return out;
}

/** Sets `values` in the fragment, keeping the other sections' keys (no history entry per change). */
export function writeState(values: Record<string, string | number>): void {
  const p = new URLSearchParams(location.hash.replace(/^#/, ''));
  for (const [k, v] of Object.entries(values)) p.set(k, String(v));
  history.replaceState(null, '', `#${p.toString()}`);
}

/** Restores a select from the fragment only to one of its own options (an unknown value keeps the default). */
export function restoreSelect(select: HTMLSelectElement, value: string | undefined): void {
  if (value !== undefined && Array.from(select.options).some((o) => o.value === value)) select.value = value;
}
