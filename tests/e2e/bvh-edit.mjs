// Edits of BVH texts for tests (the e2e tests and tests/js): a rig of another tool made from one
// that `lieshape convert` wrote.
import assert from 'node:assert/strict';

// `text` without the BVH joint `name`: its child takes its offset, its channels leave every frame
// (a rig of another tool, without CMU's upperneck; the motion itself changes, which is fine here).
export function withoutJoint(text, name) {
  const lines = text.split('\n');
  const at = lines.findIndex((l) => l.trim() === `JOINT ${name}`);
  assert.ok(at > 0, `no joint ${name}`);
  const offset = lines[at + 2].trim().split(/\s+/).slice(1).map(Number);
  const channels = Number(lines[at + 3].trim().split(/\s+/)[1]);
  let before = 0;  // channels of the joints listed before it
  for (let i = 0; i < at; ++i) if (/^\s*CHANNELS/.test(lines[i])) before += Number(lines[i].trim().split(/\s+/)[1]);
  let depth = 0;
  let close = -1;
  for (let i = at + 1; i < lines.length && close < 0; ++i) {
    if (lines[i].trim() === '{') depth++;
    if (lines[i].trim() === '}' && --depth === 0) close = i;
  }
  const child = lines.findIndex((l, i) => i > at + 3 && /^\s*OFFSET/.test(l));
  const moved = lines[child].trim().split(/\s+/).slice(1).map((v, k) => Number(v) + offset[k]);
  lines[child] = lines[child].replace(/OFFSET.*/, `OFFSET ${moved.join(' ')}`);
  const motion = lines.findIndex((l) => l.trim() === 'MOTION');
  const drop = new Set([at, at + 1, at + 2, at + 3, close]);
  return lines
    .map((l, i) => {
      if (i <= motion + 2 || l.trim() === '') return l;
      const v = l.trim().split(/\s+/);
      v.splice(before, channels);
      return v.join(' ');
    })
    .filter((_, i) => !drop.has(i))
    .join('\n');
}
