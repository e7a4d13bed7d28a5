// The buffers of the typed arrays in a worker's reply, to be transferred rather than copied: a
// copy is deserialized on the page's main thread (an elastic mean's result with a 20,000-frame
// member, ~30 MB of curves, held it for 200-270 ms of CPU).

/** The ArrayBuffers of the typed arrays in `v` (objects and arrays up to `maxDepth` levels deep). */
export function transferables(v: unknown, maxDepth = 6, out: Transferable[] = [], depth = 0): Transferable[] {
  if (depth > maxDepth || v === null || typeof v !== 'object') return out;
  if (ArrayBuffer.isView(v)) {
    if (!out.includes(v.buffer as ArrayBuffer)) out.push(v.buffer as ArrayBuffer);
    return out;
  }
  for (const x of Array.isArray(v) ? v : Object.values(v)) transferables(x, maxDepth, out, depth + 1);
  return out;
}
