// Lyndon words, their standard bracketing and Witt's formula (thesis 4.3.2, Tables 4.1-4.2,
// 4.29-4.30), from the core's signature module.
import { clear, el } from '../common/dom';
import type { ComputeClient } from '../compute/client';
import { readState, urlInt, writeState } from './url-state';

interface Words {
  words: Int32Array[];
  labels: string[];
  levels: Int32Array;
}

export async function mountLyndon(root: HTMLElement, client: ComputeClient): Promise<void> {
  const initial = readState();
  const dim = el('input', { type: 'number', min: 1, max: 6, value: urlInt(initial, 'lyndon-d', 1, 6, 3), id: 'lyndon-d' });
  const level = el('input', { type: 'number', min: 1, max: 6, value: urlInt(initial, 'lyndon-level', 1, 6, 3), id: 'lyndon-level' });
  const table = el('table', { class: 'teach-table', id: 'lyndon-table' });
  const witt = el('table', { class: 'teach-table', id: 'witt-table' });
  const note = el('p', { class: 'summary', 'aria-live': 'polite' });
  root.append(
    el(
      'article',
      { class: 'teach', id: 'lyndon-section' },
      el('h2', { text: '5. Lyndon words and the size of the log-signature (Tables 4.1–4.2)' }),
      el('p', {
        text:
          'The log-signature log⊗ S(x) (4.19) lies in the free Lie algebra over the d coordinates of the curve’s Lie algebra (d = 3n for SO(3)ⁿ). lieshape, like iisignature, writes it in the Lyndon basis: a Lyndon word is strictly smaller than each of its proper suffixes; each word w = uv (v its longest proper Lyndon suffix) gives the bracket σ(w) = [σ(u), σ(v)], e.g. 122 → [[1,2],2] (Table 4.1). Their number up to level n is Witt’s formula W(d, n) = Σ_{l≤n} (1/l) Σ_{x|l} μ(l/x) d^x (4.29) with the Möbius function μ (4.30) — the length of the truncated log-signature (Table 4.2). The distance d_sig*(c₁, c₂) = ‖a/‖a‖ − b/‖b‖‖ of the log-signatures a, b (4.28) is what the demo’s “log-signature” matrix shows.',
      }),
      el('div', { class: 'controls' }, el('label', {}, 'letters d', dim), el('label', {}, 'truncation level n', level)),
      note,
      el('div', { class: 'figures' }, el('figure', {}, el('figcaption', { text: 'Lyndon words and their bracketing' }), table), el('figure', {}, el('figcaption', { text: 'Witt dimensions W(d, n) (4.29)' }), witt)),
    ),
  );

  // Each render asks the worker several times; only the latest inputs' answers are drawn (a
  // render overtaken by a newer one draws nothing), and everything is drawn at once at the end.
  let generation = 0;
  const render = async () => {
    const mine = ++generation;
    const d = Number(dim.value), n = Number(level.value);
    const bad = [[dim, d, 'letters d'], [level, n, 'truncation level n']].find(([, v]) => !(Number.isInteger(v) && (v as number) >= 1 && (v as number) <= 6));
    for (const input of [dim, level]) input.setAttribute('aria-invalid', input === bad?.[0] ? 'true' : 'false');
    if (bad) {
      note.textContent = `${bad[2] as string} must be a whole number from 1 to 6; got “${(bad[0] as HTMLInputElement).value}”. Nothing was recomputed.`;
      note.setAttribute('role', 'alert');
      return;
    }
    note.removeAttribute('role');
    writeState({ 'lyndon-d': d, 'lyndon-level': n });
    const w = await client.call<{ total: number; perLevel: number[] }>('wittDimension', [d, n]);
    const words = w.total > 400 ? undefined : await client.call<Words>('lyndonWords', [d, n]);
    const ds = [...new Set([2, 3, d, 69])].sort((a, b) => a - b);
    const levels = [1, 2, 3, 4, 5, 6, 7];
    const totals = new Map<string, number | undefined>();
    for (const dd of ds)
      for (const l of levels) {
        try {
          totals.set(`${dd},${l}`, (await client.call<{ total: number }>('wittDimension', [dd, l])).total);
        } catch {
          totals.set(`${dd},${l}`, undefined);
        }
      }
    if (mine !== generation) return;

    clear(table);
    if (!words) {
      note.textContent = `W(${d}, ${n}) = ${w.total} words — too many to list; lower d or n.`;
    } else {
      note.textContent = `${words.labels.length} Lyndon ${words.labels.length === 1 ? 'word' : 'words'} over ${d} ${d === 1 ? 'letter' : 'letters'} up to length ${n} (= W(${d}, ${n}), 4.29).`;
      table.append(el('thead', {}, el('tr', {}, el('th', { text: '#' }), el('th', { text: 'word' }), el('th', { text: 'bracketing σ(w)' }), el('th', { text: 'level' }))));
      const tb = el('tbody');
      words.labels.forEach((label, i) => tb.append(el('tr', {}, el('td', { text: String(i + 1) }), el('td', { text: Array.from(words.words[i]!).join('') }), el('td', { text: label }), el('td', { text: String(words.levels[i]) }))));
      table.append(tb);
    }
    clear(witt);
    witt.append(el('thead', {}, el('tr', {}, el('th', { text: 'd \\ n' }), ...levels.map((l) => el('th', { text: String(l) })))));
    const tb = el('tbody');
    for (const dd of ds) {
      const row = el('tr', {}, el('th', { scope: 'row', text: dd === 69 ? '69 (SO(3)²³)' : String(dd) }));
      for (const l of levels) {
        const total = totals.get(`${dd},${l}`);
        // The CSV export takes data-value (plain digits) over the text.
        row.append(total === undefined ? el('td', { text: '—' }) : el('td', { text: total.toLocaleString('en'), 'data-value': total }));
      }
      tb.append(row);
    }
    witt.append(tb);
  };
  dim.addEventListener('change', () => void render());
  level.addEventListener('change', () => void render());
  await render();
}
