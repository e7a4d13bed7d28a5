// BVH files made at test time (never committed): a chain of joints under Hips, any number of frames.
import { statSync, writeFileSync } from 'node:fs';

// A chain of `joints` joints under the root (Hips), each with three rotation channels.
export function hierarchy(joints) {
  const lines = ['HIERARCHY', 'ROOT Hips', '{', '  OFFSET 0 0 0', '  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation'];
  for (let j = 1; j < joints; j++) lines.push(`${'  '.repeat(j)}JOINT Bone${j}`, `${'  '.repeat(j)}{`, `${'  '.repeat(j + 1)}OFFSET 0 5 0`, `${'  '.repeat(j + 1)}CHANNELS 3 Zrotation Xrotation Yrotation`);
  lines.push(`${'  '.repeat(joints)}End Site`, `${'  '.repeat(joints)}{`, `${'  '.repeat(joints + 1)}OFFSET 0 3 0`, `${'  '.repeat(joints)}}`);
  for (let j = joints - 1; j >= 0; j--) lines.push(`${'  '.repeat(j)}}`);
  return lines.join('\n');
}

// `frames` frames, cycling through 120 distinct frame lines.
export function bigBvh(path, { joints, frames }) {
  const cycle = Array.from({ length: 120 }, (_, f) => {
    const v = [(0.4 * f).toFixed(4), '90.0000', '0.0000'];
    for (let j = 0; j < joints; j++) for (let c = 0; c < 3; c++) v.push((25 * Math.sin((2 * Math.PI * f) / 120 + 0.7 * j + c)).toFixed(6));
    return v.join(' ');
  });
  const body = Array.from({ length: frames }, (_, f) => cycle[f % cycle.length]).join('\n');
  writeFileSync(path, `${hierarchy(joints)}\nMOTION\nFrames: ${frames}\nFrame Time: 0.008333\n${body}\n`);
  return statSync(path).size;
}
