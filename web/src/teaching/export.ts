// Exports of the teaching page's figures for slides and handouts: every figure gets "PNG" for
// its canvas (at the device pixel ratio: the backing store, not a screenshot) and "CSV" for its
// table (the cells' full values where the page keeps them in data-value, else the text shown).
import { el } from '../common/dom';
import { downloadCanvas, downloadText } from '../analysis/export';

function csvField(s: string): string {
  return /[",\n\r]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
}

/** A table as CSV: header rows and body rows, one line each. */
export function tableCsv(table: HTMLTableElement): string {
  return [...table.querySelectorAll('tr')]
    .map((tr) => [...tr.querySelectorAll('th, td')].map((c) => csvField((c as HTMLElement).dataset['value'] ?? c.textContent ?? '')).join(','))
    .join('\n') + '\n';
}

/** Adds export buttons to every figure (or `.exportable` block) below `root` that holds a canvas or a table. */
export function addFigureExports(root: HTMLElement): void {
  for (const figure of root.querySelectorAll<HTMLElement>('figure, .exportable')) {
    const canvas = figure.querySelector('canvas');
    const table = figure.querySelector('table');
    if (!canvas && !table) continue;
    const id = (canvas ?? table)!.id || 'figure';
    const bar = el('div', { class: 'figure-export' });
    if (canvas)
      bar.append(el('button', { type: 'button', id: `${id}-png`, text: 'PNG', 'aria-label': `download this figure as PNG (${id})` }));
    if (table)
      bar.append(el('button', { type: 'button', id: `${id}-csv`, text: 'CSV', 'aria-label': `download this table as CSV (${id})` }));
    bar.addEventListener('click', (e) => {
      const b = (e.target as HTMLElement).closest('button');
      if (!b) return;
      if (b.id.endsWith('-png')) downloadCanvas(`lieshape-${id}.png`, figure.querySelector('canvas')!);
      else {
        // A table computed for one setting names it (data-export-suffix, e.g. "SO3-25").
        const t = figure.querySelector('table')!;
        const suffix = t.dataset['exportSuffix'];
        downloadText(`lieshape-${id}${suffix ? `-${suffix}` : ''}.csv`, tableCsv(t), 'text/csv');
      }
    });
    figure.append(bar);
  }
}
