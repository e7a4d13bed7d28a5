// The demo rewrites the core's CLI / npm advice as what to do in the page (web/src/common/page_advice.ts)
// by matching the core's own words: these tests give it the core's real messages, so a change of
// wording in cpp/ that the page no longer recognises fails here rather than reaching a page user.
import { beforeAll, describe, expect, it } from 'vitest';
import { createLieshape, type Lieshape, LieshapeError } from '../../dist/index.js';
import { pageAdvice } from '../../web/src/common/page_advice.js';
import { smoothSo3Curve } from './helpers.js';

const cliAdvice = /--[a-z]+(?!-mib)|\bnpm\b|maxTableMiB|samplesPerSecond/;

let ls: Lieshape;
beforeAll(async () => {
  ls = await createLieshape();
});

function messageOf(f: () => unknown): string {
  try {
    f();
  } catch (e) {
    expect(e).toBeInstanceOf(LieshapeError);
    return (e as LieshapeError).message;
  }
  throw new Error('expected an error');
}

describe('pageAdvice on the core messages', () => {
  it('the DP table limit: the page names its Resolution and frame range instead of flags', () => {
    const a = smoothSo3Curve(ls, 40, 3, 1);
    const b = smoothSo3Curve(ls, 200, 3, 5);
    const core = messageOf(() => ls.align(a, b, { exact: true, maxTableMiB: 0.01 }));
    expect(core).toMatch(/--samples-per-second/); // the core's advice, for the CLI and npm
    const page = pageAdvice(core);
    expect(page).toMatch(/choose a lower Resolution/);
    expect(page).toMatch(/needs .* of tables .* above the limit of 10\.2 KiB/); // the rest kept
    expect(page.replace('--max-table-mib', '')).not.toMatch(cliAdvice);
  });
});
