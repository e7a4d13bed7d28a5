// Reading the teaching page's number inputs: a value out of range is refused with a message that
// names the input and its range, never clamped silently.

/** An integer input's value, or a RangeError naming the input and its range (aria-invalid set). */
export function readInt(input: HTMLInputElement, name: string, min: number, max: number): number {
  const v = Number(input.value);
  const ok = input.value.trim() !== '' && Number.isInteger(v) && v >= min && v <= max;
  input.setAttribute('aria-invalid', ok ? 'false' : 'true');
  if (!ok) throw new RangeError(`${name} must be a whole number from ${min} to ${max}; got “${input.value}”. Nothing was recomputed.`);
  return v;
}
