// Section 8 of the teaching page: exercises whose answers the core computes (never stored in the
// page), with parameters drawn from a seed that the URL carries (#ex-seed=N), so that a lecturer
// can hand out one set and students see the same numbers.
import type { Curve, DpTrace, LyndonWords, SignatureSteps, WittDimension } from 'lieshape';
import { el } from '../common/dom';
import type { ComputeClient } from '../compute/client';
import { TEACHING_DP } from './synthetic';
import { noteBadValue, own, readState, writeState } from './url-state';

/** mulberry32: a small seeded generator, so that a seed gives the same exercises everywhere. */
export function seededRandom(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

interface Exercise {
  id: string;
  prompt: string;
  /** count: a whole number, typed as one (91, not 91.05 or 0x5b). */
  kind: 'number' | 'count' | 'text';
  /** Shown after a wrong answer: where to look, without the answer. */
  hint: string;
  /** The answer, computed by the core; `explain` is shown after a check. */
  solve: () => Promise<{ value: number | string; explain: string }>;
}

const pick = <T>(r: () => number, xs: readonly T[]): T => xs[Math.floor(r() * xs.length)]!;
/** A factor in a product as one writes it: 2, (−1). */
const signed = (v: number) => (v < 0 ? `(−${-v})` : String(v));

function exercises(seed: number, client: ComputeClient): Exercise[] {
  const r = seededRandom(seed);
  const m = pick(r, [3, 4, 5, 6]);
  const n = pick(r, [2, 3, 4]);
  const d = 3 * n;
  const lvl = pick(r, [2, 3]);
  const [ax, ay, bx, by] = [1 + Math.floor(r() * 3), Math.floor(r() * 3) - 1, Math.floor(r() * 3) - 1, 1 + Math.floor(r() * 3)];
  const [u, v] = [1 + Math.floor(r() * 4), 1 + Math.floor(r() * 4)];
  const word = pick(r, ['1122', '1222', '1112']);  // the level-4 Lyndon words over 2 letters
  const N = pick(r, [6, 8, 10]);
  return [
    {
      id: 'ex-neighbours',
      hint: 'Hint: (3.30) keeps the steps (i − k, j − l) with both parts in 1 … m and no common divisor; count the coprime pairs (section 2 draws them for a node).',
      kind: 'count',
      prompt: `A node (i, j) with i, j > ${m}: how many predecessors (k, l) does the DP try at depth m = ${m} (3.30)?`,
      solve: async () => {
        const eq = await client.call<Curve>('syntheticCurve', ['SO3', 1, 1, m + 2, null]);
        const t = await client.call<DpTrace>('traceDp', [eq, eq, { depth: m, ...TEACHING_DP }]);
        const node = (m + 1) * (t.n2 + 1) + (m + 1);
        const count = t.offsets[node + 1]! - t.offsets[node]!;
        return { value: count, explain: `|N(i, j)| = ${count}: the pairs (i − k, j − l) in {1, …, ${m}}² with gcd 1 (counted in the core's recorded DP).` };
      },
    },
    {
      id: 'ex-witt',
      hint: 'Hint: Witt’s formula (4.29) with d = 3n letters, summed over the levels 1 … L; section 5 computes W(d, n) for any d and n.',
      kind: 'count',
      prompt: `How many coordinates does the level-${lvl} log-signature of a curve in SO(3)^${n} have (the curve's Lie algebra has d = ${d} coordinates)?`,
      solve: async () => {
        const w = await client.call<WittDimension>('wittDimension', [d, lvl]);
        return { value: w.total, explain: `Witt's formula (4.29): W(${d}, ${lvl}) = ${w.perLevel.join(' + ')} = ${w.total}.` };
      },
    },
    {
      id: 'ex-levy',
      hint: 'Hint: the Lévy area is the signed area between the path and its chord — here a triangle with sides Δ₁ and Δ₂, area ½ (Δ₁ × Δ₂), positive counter-clockwise; section 6 steps through such a path.',
      kind: 'number',
      prompt: `The planar path (0, 0) → (${ax}, ${ay}) → (${ax + bx}, ${ay + by}): what is its Lévy area, the coordinate of [1,2] in its log-signature?`,
      solve: async () => {
        const s = await client.call<SignatureSteps>('signatureSteps', [Float64Array.from([0, 0, ax, ay, ax + bx, ay + by]), { dim: 2, level: 2 }]);
        return { value: s.lyndon[2]!, explain: `[1,2] = ${s.lyndon[2]!.toPrecision(4)}: half the signed area of the triangle closed by the chord, ½ (Δ₁ × Δ₂) = ½ (${signed(ax)}·${signed(by)} − ${signed(ay)}·${signed(bx)}).` };
      },
    },
    {
      id: 'ex-segment',
      hint: 'Hint: a straight segment’s signature is the tensor exponential of its increment (4.6–4.7); at level 2 a word i₁i₂ has the coefficient Δ_{i₁}Δ_{i₂}/2!.',
      kind: 'number',
      prompt: `One straight segment with increment Δ = (${u}, ${v}): what is the coefficient of the word 12 in its signature exp(Δ) (4.6)?`,
      solve: async () => {
        const s = await client.call<SignatureSteps>('signatureSteps', [Float64Array.from([0, 0, u, v]), { dim: 2, level: 2 }]);
        return { value: s.segments[0]![4]!, explain: `exp(Δ) at level 2 is Δ ⊗ Δ / 2!, so the 12 coefficient is Δ₁Δ₂/2 = ${u}·${v}/2 = ${s.segments[0]![4]}.` };
      },
    },
    {
      id: 'ex-bracket',
      hint: 'Hint: split w = uv with v the longest proper suffix of w that is itself a Lyndon word, then bracket u and v the same way (σ(12) = [1,2]; Table 4.1, section 5).',
      kind: 'text',
      prompt: `Write the standard bracketing σ(w) of the Lyndon word w = ${word} (as in Table 4.1, e.g. [[1,2],2]).`,
      solve: async () => {
        const w = await client.call<LyndonWords>('lyndonWords', [2, 4]);
        const k = w.words.findIndex((x) => Array.from(x).join('') === word);
        return { value: w.labels[k]!, explain: `w = uv with v the longest proper suffix of w that is a Lyndon word; σ(w) = [σ(u), σ(v)]: ${w.labels[k]}.` };
      },
    },
    {
      id: 'ex-self',
      hint: 'Hint: which path does the DP find when a curve is aligned to itself, and what does each of its steps cost in (3.26)? No energy is negative.',
      kind: 'number',
      prompt: `Align a curve with ${N} segments to itself at depth ${m}. What is the DP energy A(N, N)?`,
      solve: async () => {
        const eq = await client.call<Curve>('syntheticCurve', ['SO3', 1, 2, N + 1, null]);
        const t = await client.call<DpTrace>('traceDp', [eq, eq, { depth: m, ...TEACHING_DP }]);
        return { value: t.energy, explain: `0: the diagonal path (φ = id) has E² = ∫‖q − q‖² = 0 on every step, and no energy is negative. (The core reports A(N, N) = ${t.energy.toExponential(2)}: (3.26) subtracts nearly equal sums, so the zero carries rounding.)` };
      },
    },
  ];
}

/** The answer formats understood, as the page states them. */
export const ANSWER_FORMATS = 'Numbers: a decimal (3.5, 3,5, 3.50, 3.5e0) or a fraction of whole numbers (7/2, −7/2). Counts: a whole number (19, also 19.0). Brackets: as in Table 4.1, e.g. [[1,2],2].';

/**
 * The number a typed answer states, or null when it is not in an understood format: a decimal
 * (',' or '.', optional exponent) or a fraction of whole numbers a/b (b > 0); a count: a whole
 * number, trailing zeros after the point allowed. No hex, no "1e", no spaces inside a number.
 */
export function parseAnswer(given: string, kind: 'number' | 'count'): number | null {
  const t = given.trim().replace(/^−/, '-');
  if (kind === 'count') return /^[+-]?\d+([.,]0*)?$/.test(t) ? Number(t.replace(',', '.')) : null;
  const frac = /^([+-]?\d+)\s*\/\s*(\d+)$/.exec(t);
  if (frac) return Number(frac[2]) > 0 ? Number(frac[1]) / Number(frac[2]) : null;
  if (!/^[+-]?(\d+([.,]\d*)?|[.,]\d+)([eE][+-]?\d+)?$/.test(t)) return null;
  const g = Number(t.replace(',', '.'));
  return Number.isFinite(g) ? g : null;
}

/**
 * A number answer: within 1e-3 relative (or 1e-9 absolute) of the core's value; a count: the
 * whole number itself; a text answer: equal without spaces.
 */
export function isCorrect(given: string, expected: number | string, kind: 'number' | 'count' | 'text' = 'number'): boolean {
  if (typeof expected === 'string') return given.replace(/\s+/g, '') === expected.replace(/\s+/g, '');
  const g = parseAnswer(given, kind === 'count' ? 'count' : 'number');
  if (g === null) return false;
  if (kind === 'count') return g === expected;
  return Math.abs(g - expected) <= Math.max(1e-9, 1e-3 * Math.abs(expected));
}

export async function mountExercises(root: HTMLElement, client: ComputeClient): Promise<void> {
  const state = readState();
  const validSeed = (text: string | undefined) => text !== undefined && /^\d+$/.test(text.trim()) && Number(text) <= 1e9;
  const urlSeed = own(state, 'ex-seed');
  if (urlSeed !== undefined && !validSeed(urlSeed)) noteBadValue('ex-seed', urlSeed, 1);
  const seedInput = el('input', { type: 'number', min: 0, step: 1, id: 'ex-seed', value: urlSeed !== undefined && validSeed(urlSeed) ? urlSeed : '1' });
  const fresh = el('button', { type: 'button', id: 'ex-new', text: 'New numbers' });
  const list = el('ol', { class: 'exercises', id: 'ex-list' });
  const score = el('p', { class: 'summary', 'aria-live': 'polite', id: 'ex-score' });
  root.append(
    el(
      'article',
      { class: 'teach', id: 'exercises-section' },
      el('h2', { text: '8. Exercises' }),
      el('p', { text: 'Six questions on the sections above. The answers are computed by the same core when you press “Check”, never stored in the page. The seed picks the numbers and is part of the address (#ex-seed=…), so a shared link gives everyone the same set.' }),
      el('p', { id: 'ex-formats', text: `Accepted answers. ${ANSWER_FORMATS}` }),
      el('div', { class: 'controls' }, el('label', {}, 'seed of the numbers', seedInput), fresh),
      list,
      score,
    ),
  );
  const solved = new Set<string>();
  let generation = 0;  // a Check still running when the set is rebuilt is not credited to the new set
  const build = () => {
    const seed = Number(seedInput.value);
    if (!validSeed(seedInput.value)) {
      seedInput.setAttribute('aria-invalid', 'true');
      score.textContent = `seed of the numbers must be a whole number from 0 to 10⁹; got “${seedInput.value}”. The exercises were not changed.`;
      return;
    }
    seedInput.setAttribute('aria-invalid', 'false');
    writeState({ 'ex-seed': seed });
    const mine = ++generation;
    solved.clear();
    list.replaceChildren();
    const all = exercises(seed, client);
    const update = () => {
      score.textContent = `${solved.size} of ${all.length} answered correctly.`;
      root.dataset['exSolved'] = String(solved.size);
    };
    for (const ex of all) {
      const input = el('input', { type: 'text', id: `${ex.id}-answer`, inputmode: ex.kind === 'count' ? 'numeric' : ex.kind === 'number' ? 'decimal' : 'text', 'aria-label': `answer to: ${ex.prompt}` });
      const check = el('button', { type: 'button', id: `${ex.id}-check`, text: 'Check' });
      const feedback = el('p', { class: 'feedback', id: `${ex.id}-feedback`, 'aria-live': 'polite' });
      const run = async () => {
        check.disabled = true;
        delete feedback.dataset['correct'];  // no stale verdict while the core computes the answer
        feedback.textContent = 'Checking…';
        try {
          const { value, explain } = await ex.solve();
          if (mine !== generation) return;
          const ok = isCorrect(input.value, value, ex.kind);
          const unread = !ok && ex.kind !== 'text' && input.value.trim() !== '' && parseAnswer(input.value, ex.kind === 'count' ? 'count' : 'number') === null;
          feedback.textContent = ok
            ? `Correct. ${explain}`
            : input.value.trim() === ''
              ? 'Type an answer first.'
              : unread
                ? `“${input.value.trim()}” is not read as ${ex.kind === 'count' ? 'a whole number' : 'a number'}, so it was not judged. ${ANSWER_FORMATS}`
                : `Not quite — try again. ${ex.hint}`;
          feedback.dataset['correct'] = String(ok);
          if (ok) solved.add(ex.id);
          else solved.delete(ex.id);
          update();
        } catch (e) {
          feedback.textContent = `Error: ${e instanceof Error ? e.message : String(e)}`;
        } finally {
          check.disabled = false;
        }
      };
      check.addEventListener('click', () => void run());
      input.addEventListener('keydown', (e) => {
        if (e.key === 'Enter') void run();
      });
      list.append(el('li', { id: ex.id, 'data-prompt': ex.prompt }, el('p', { text: ex.prompt }), el('div', { class: 'controls' }, input, check), feedback));
    }
    update();
    root.dataset['exReady'] = 'true';
  };
  seedInput.addEventListener('change', build);
  fresh.addEventListener('click', () => {
    seedInput.value = String(Math.floor(Math.random() * 1e6));
    build();
  });
  build();
}
