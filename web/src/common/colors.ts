// Colour maps: viridis (perceptually uniform) for matrices, a categorical palette for labels.
import { interpolateViridis, schemeTableau10 } from 'd3-scale-chromatic';

/** viridis(t), t in [0, 1], as a CSS colour string. */
export function viridis(t: number): string {
  return interpolateViridis(Math.min(1, Math.max(0, t)));
}

let table: Uint8ClampedArray | null = null;

/** 256-entry RGB lookup table of viridis (for filling pixels); computed once. */
export function viridisTable(): Uint8ClampedArray {
  if (table) return table;
  const lut = new Uint8ClampedArray(256 * 3);
  for (let i = 0; i < 256; ++i) {
    const c = interpolateViridis(i / 255);
    const m = /rgb\((\d+), ?(\d+), ?(\d+)\)/.exec(c) ?? /#(..)(..)(..)/.exec(c);
    if (!m) continue;
    const parse = (s: string) => (c.startsWith('#') ? parseInt(s, 16) : Number(s));
    lut[3 * i] = parse(m[1]!);
    lut[3 * i + 1] = parse(m[2]!);
    lut[3 * i + 2] = parse(m[3]!);
  }
  table = lut;
  return lut;
}

/** Colour of label class `i`. */
export function labelColor(i: number): string {
  return schemeTableau10[i % schemeTableau10.length]!;
}
