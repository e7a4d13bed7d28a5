// Section 7b of the teaching page: chapter 4's truncation experiment (4.31), live. The study runs
// in the core (Lieshape.truncationStudy, cpp/signature/chapter4_experiments.hpp (b)) on the
// thesis's 12 synthetic curves of a group; this file lays out its rows.
import type { TruncationRow } from 'lieshape';
import { el } from '../common/dom';
import type { ComputeClient } from '../compute/client';
import { readState, restoreSelect, urlChoice, writeState } from './url-state';

const GROUPS: Record<string, { group: 'SO3' | 'SE3'; factors: number; d: number; maxLevel: number; label: string }> = {
  SO3: { group: 'SO3', factors: 1, d: 3, maxLevel: 5, label: 'SO(3)' },
  SE3: { group: 'SE3', factors: 1, d: 6, maxLevel: 5, label: 'SE(3)' },
  SO3x3: { group: 'SO3', factors: 3, d: 9, maxLevel: 4, label: 'SO(3)³' },
  SE3x3: { group: 'SE3', factors: 3, d: 18, maxLevel: 4, label: 'SE(3)³' },
};

const num = (v: number) => (Number.isFinite(v) ? v.toPrecision(3) : 'undefined');

export async function mountTruncation(root: HTMLElement, client: ComputeClient): Promise<void> {
  const initial = readState();
  const group = el('select', { id: 'trunc-group' }, ...Object.entries(GROUPS).map(([k, g]) => el('option', { value: k, text: g.label })));
  group.value = urlChoice(initial, 'trunc-group', Object.keys(GROUPS), 'SO3');
  const input = el('select', { id: 'trunc-input' }, el('option', { value: 'increments', text: 'increments (4.13)' }), el('option', { value: 'thesis', text: 'velocity points (thesis code)' }));
  input.value = urlChoice(initial, 'trunc-input', ['increments', 'thesis'], 'increments');
  const levels = el('select', { id: 'trunc-levels' });
  const run = el('button', { type: 'button', id: 'trunc-run', text: 'Run the truncation study' });
  const status = el('p', { class: 'summary', 'aria-live': 'polite', id: 'trunc-status' });
  const table = el('table', { class: 'teach-table', id: 'trunc-table' });
  const fillLevels = () => {
    const max = (Object.hasOwn(GROUPS, group.value) ? GROUPS[group.value]! : GROUPS['SO3']!).maxLevel;
    const keep = Number(levels.value) || Math.min(4, max);
    levels.replaceChildren(...Array.from({ length: max }, (_, k) => el('option', { value: k + 1, text: `1 … ${k + 1}` })));
    levels.value = String(Math.min(keep, max));
  };
  fillLevels();
  restoreSelect(levels, initial, 'trunc-levels');
  root.append(
    el(
      'article',
      { class: 'teach', id: 'truncation-section' },
      el('h2', { text: '7b. Chapter 4: how many levels of the log-signature? (4.31)' }),
      el('p', {
        text:
          'The log-signature truncated at level L keeps the Lyndon coordinates of levels 1 … L; a lower level is a prefix of a higher one, so the raw distance |LS_L(x) − LS_L(y)| between two curves can only grow with L (4.31). What matters for shape is whether the normalised distance d_sig* (4.28) separates the shapes: for the thesis’s 12 synthetic curves of a group (3 shapes, each as c^eq and as three reparameterisations c^eq ∘ φ_j, j = 1, 2, 3: 3 × 4 = 12; thesis 3.3.4), the ratio of the largest same-shape distance to the smallest different-shape distance is below 1 when every shape’s block is separated from the others. The cost grows as W(d, L) (4.29).',
      }),
      el('div', { class: 'controls' }, el('label', {}, 'group', group), el('label', {}, 'log-signature of', input), el('label', {}, 'levels', levels), run),
      status,
      el('figure', {}, el('figcaption', { text: 'per truncation level: length, mean raw distances, d_sig* separation' }), table),
    ),
  );

  let token = 0;
  const go = async () => {
    const my = ++token;
    const g = GROUPS[group.value]!;
    const maxLevel = Number(levels.value);
    writeState({ 'trunc-group': group.value, 'trunc-input': input.value, 'trunc-levels': maxLevel });
    run.disabled = true;
    status.textContent = `Computing the log-signatures of 12 curves in ${g.label} up to level ${maxLevel}…`;
    try {
      const rows = await client.call<TruncationRow[]>('truncationStudy', [g.group, g.factors, { input: input.value, maxLevel, samples: 100 }]);
      if (my !== token) return;
      table.replaceChildren(
        el('thead', {}, el('tr', {}, ...['L', 'length W(d, L)', 'mean raw, same shape', 'mean raw, different shapes', 'd_sig* max same', 'd_sig* min different', 'ratio', 'raw grew for every pair'].map((t) => el('th', { scope: 'col', text: t })))),
        el(
          'tbody',
          {},
          ...rows.map((r) =>
            el(
              'tr',
              { 'data-level': r.level },
              el('th', { scope: 'row', text: String(r.level) }),
              el('td', { text: r.length.toLocaleString('en'), 'data-value': r.length }),
              el('td', { text: num(r.meanRawIntra), 'data-value': r.meanRawIntra }),
              el('td', { text: num(r.meanRawInter), 'data-value': r.meanRawInter }),
              el('td', { text: num(r.maxIntra), 'data-value': r.maxIntra }),
              el('td', { text: num(r.minInter), 'data-value': r.minInter }),
              el('td', { text: `${num(r.ratio)}${r.ratio < 1 ? ' (separated)' : ''}`, 'data-value': r.ratio }),
              el('td', { text: r.level === 1 ? '—' : r.rawNonDecreasing ? 'yes' : 'no' }),
            ),
          ),
        ),
      );
      const best = rows.reduce((a, b) => (b.ratio < a.ratio ? b : a));
      status.textContent = `${g.label}, ${input.value === 'increments' ? 'increments' : 'velocity points'}: the raw distances ${rows.every((r) => r.level === 1 || r.rawNonDecreasing) ? 'never decrease' : 'DECREASE for some pair'} from one level to the next; d_sig* separates the shapes best at L = ${best.level} (ratio ${num(best.ratio)}).`;
      root.dataset['truncReady'] = 'true';
      root.dataset['truncGroup'] = group.value;
    } catch (e) {
      status.textContent = `Error: ${e instanceof Error ? e.message : String(e)}`;
    } finally {
      run.disabled = false;
    }
  };
  group.addEventListener('change', fillLevels);
  run.addEventListener('click', () => void go());
}
