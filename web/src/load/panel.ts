// The "Motions" section: drop zone + file picker (many files at once), built-in synthetic
// samples, the motion table (include, label, ASF override, frame range) and problem messages.
import { byId, clear, el } from '../common/dom';
import { acceptFiles, fetchSyntheticSamples, type MotionStore } from './motions';

export function mountLoadPanel(store: MotionStore): { loadSamples: () => Promise<void> } {
  const drop = byId('drop-zone');
  const input = byId<HTMLInputElement>('file-input');
  const tbody = byId('motion-table').querySelector('tbody')!;
  const problems = byId('problems');
  const summary = byId('motion-summary');
  const parseRow = byId('parse-row');
  const parseProgress = byId<HTMLProgressElement>('parse-progress');
  const parseText = byId('parse-text');
  const parseCancel = byId<HTMLButtonElement>('parse-cancel');
  parseCancel.addEventListener('click', () => store.cancelParsing());

  const addFiles = async (files: FileList | File[]) => {
    const list = [...files];
    if (list.length === 0) return;
    summary.textContent = `Reading ${list.length} file(s)…`;
    const { sources, problems } = acceptFiles(list);
    store.report(problems);
    if (sources.length > 0) await store.addFiles(sources);
  };

  input.addEventListener('change', () => {
    const files = input.files ? [...input.files] : [];
    input.value = '';
    void addFiles(files);
  });
  drop.addEventListener('dragover', (e) => {
    e.preventDefault();
    drop.classList.add('over');
  });
  drop.addEventListener('dragleave', () => drop.classList.remove('over'));
  drop.addEventListener('drop', (e) => {
    e.preventDefault();
    drop.classList.remove('over');
    if (e.dataTransfer?.files) void addFiles(e.dataTransfer.files);
  });
  drop.addEventListener('keydown', (e) => {
    if (e.target === drop && (e.key === 'Enter' || e.key === ' ')) {
      e.preventDefault();
      input.click();
    }
  });

  const loadSamples = async () => {
    summary.textContent = 'Loading the built-in synthetic samples…';
    try {
      await store.addFiles(await fetchSyntheticSamples(), { synthetic: true });
    } catch (e) {
      store.problems.push({ file: 'synthetic samples', message: e instanceof Error ? e.message : String(e) });
      store.dispatchEvent(new Event('change'));
    }
  };
  byId('load-samples').addEventListener('click', () => void loadSamples());
  byId('clear-motions').addEventListener('click', () => void store.clear());

  const render = () => {
    // Problems (as text).
    clear(problems);
    if (store.problems.length) {
      const ul = el('ul');
      for (const p of store.problems) ul.append(el('li', { text: p.message }));
      problems.append(el('strong', { text: 'Problems with the loaded files:' }), ul, el('button', { type: 'button', id: 'dismiss-problems', text: 'Dismiss' }));
      problems.querySelector('#dismiss-problems')!.addEventListener('click', () => store.clearProblems());
    }
    // Motions waiting for their skeleton: listed while they wait (they leave the list once an ASF
    // is loaded or chosen for them), so they are not found only in their row's status.
    const waiting = store.motions.filter((m) => m.status === 'error' && !m.bvh && !m.asf);
    if (waiting.length) {
      const ul = el('ul', { id: 'waiting-for-skeleton' });
      for (const m of waiting) ul.append(el('li', { text: m.error }));
      problems.append(el('strong', { text: `Not computed until their skeleton (ASF) is loaded or chosen in the table:` }), ul);
    }
    // Keep focus on the edited field across re-renders.
    const focused = document.activeElement as HTMLElement | null;
    const focusKey = focused?.dataset['key'];
    clear(tbody);
    for (const m of store.motions) {
      const tr = el('tr', { 'data-motion': m.name });
      const use = el('input', { type: 'checkbox', 'aria-label': `use ${m.name}`, 'data-key': `use-${m.id}` });
      use.checked = m.included;
      use.addEventListener('change', () => store.setIncluded(m.id, use.checked));
      const label = el('input', { type: 'text', value: m.label, 'aria-label': `label of ${m.name}`, 'data-key': `label-${m.id}` });
      label.addEventListener('change', () => store.setLabel(m.id, label.value));
      const asf = el('select', { 'aria-label': `skeleton for ${m.name}`, 'data-key': `asf-${m.id}` });
      if (m.bvh) asf.append(el('option', { value: '', text: '(in the BVH)' }));
      else if (!m.asf) asf.append(el('option', { value: '', text: '(none)' }));
      if (!m.bvh) for (const a of store.asfNames) asf.append(el('option', { value: a, text: a }));
      asf.value = m.asf;
      asf.disabled = m.bvh;
      asf.addEventListener('change', () => void store.setAsf(m.id, asf.value));
      const start = el('input', { type: 'number', min: 0, step: 1, value: m.start, 'aria-label': `first frame of ${m.name}`, 'data-key': `start-${m.id}` });
      const end = el('input', { type: 'number', min: 2, step: 1, value: m.end, 'aria-label': `end frame (exclusive) of ${m.name}`, 'data-key': `end-${m.id}` });
      const onRange = () => {
        const err = store.setRange(m.id, Number(start.value), Number(end.value));
        if (err) {
          store.problems.push({ file: m.name, message: err });
          store.dispatchEvent(new Event('change'));
        }
      };
      start.addEventListener('change', onRange);
      end.addEventListener('change', onRange);
      start.disabled = end.disabled = m.status !== 'ok';
      const nameCell = el('td', {}, m.name);
      if (m.synthetic) nameCell.append(el('span', { class: 'synthetic-tag', text: 'synthetic' }));
      const status = el('td', { class: `status-${m.status}`, text: m.status === 'ok' ? 'ok' : m.status === 'pending' ? 'parsing…' : m.error });
      const remove = el('button', { type: 'button', 'aria-label': `remove ${m.name}`, text: '✕' });
      remove.addEventListener('click', () => store.remove(m.id));
      tr.append(el('td', {}, use), nameCell, el('td', {}, label), el('td', {}, asf), el('td', {}, start), el('td', {}, end), el('td', { text: m.frames ? String(m.frames) : '' }), status, el('td', {}, remove));
      tbody.append(tr);
    }
    if (focusKey) (tbody.querySelector(`[data-key="${focusKey}"]`) as HTMLElement | null)?.focus();
    const ready = store.ready.length;
    const pending = store.motions.filter((m) => m.status === 'pending').length;
    const bad = store.motions.filter((m) => m.status === 'error').length;
    const parsing = store.parsing;
    parseRow.hidden = parsing === null;
    parseCancel.disabled = parsing === null;
    if (parsing) {
      parseProgress.value = parsing.total > 0 ? parsing.done / parsing.total : 0;
      parseText.textContent = `Reading motions: ${parsing.done} of ${parsing.total} parsed`;
    }
    summary.textContent = `${store.motions.length} motion(s): ${ready} ready for analysis${pending ? `, ${pending} parsing` : ''}${bad ? `, ${bad} with errors` : ''}.`;
  };
  // At most one re-render per animation frame, however many changes arrive.
  let queued = false;
  store.addEventListener('change', () => {
    if (queued) return;
    queued = true;
    requestAnimationFrame(() => {
      queued = false;
      render();
    });
  });
  render();
  return { loadSamples };
}
