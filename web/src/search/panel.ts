// The "Search" section: choose a motion as the query (its frame range), find where it occurs in
// the WHOLE file of every other loaded motion (subsequence search, Lieshape.searchSubsequence, in the
// compute workers that hold the clips), show each match as a highlighted window on that clip's
// timeline next to the clip's own range, and play query and match side by side in the viewer.
import type { Curve, PresetInfo, SearchOptions } from 'lieshape';
import { byId, clear, el, formatMs } from '../common/dom';
import { type ComputeClient, describeError, overCommonJoints } from '../compute/client';
import type { Motion, MotionStore } from '../load/motions';
import { alignOptions, type CurveOptions, curveOptions, type Method } from '../analysis/method';

export interface SearchMatch {
  id: number;
  start: number;
  end: number;
  distance: number;
}

export function mountSearchPanel(
  store: MotionStore,
  client: ComputeClient,
  method: () => Method,
  play: (query: number, match: SearchMatch) => void,
): void {
  const select = byId<HTMLSelectElement>('search-query');
  const run = byId<HTMLButtonElement>('search-run');
  const cancel = byId<HTMLButtonElement>('search-cancel');
  const status = byId('search-status');
  const list = byId('search-results');
  let controller: AbortController | null = null;

  const fill = () => {
    const prev = select.value;
    clear(select);
    for (const m of store.motions.filter((x) => x.status === 'ok'))
      select.append(el('option', { value: String(m.id), text: `${m.name} — ${m.label} [${m.start}, ${m.end})` }));
    if ([...select.options].some((o) => o.value === prev)) select.value = prev;
    run.disabled = select.options.length < 2 || controller !== null;
  };
  let timer = 0;
  store.addEventListener('change', () => {
    clearTimeout(timer);
    timer = window.setTimeout(fill, 250);
  });
  fill();

  const row = (q: Motion, m: Motion): { li: HTMLElement; show: (r: SearchMatch | string) => void } => {
    const frames = m.frames;
    const own = el('span', { class: 'own', title: `this clip's own range [${m.start}, ${m.end})` });
    own.style.left = `${(100 * m.start) / frames}%`;
    own.style.width = `${(100 * (m.end - m.start)) / frames}%`;
    const win = el('span', { class: 'match' });
    win.hidden = true;
    const bar = el('div', { class: 'search-timeline', role: 'img', 'aria-label': `timeline of ${m.name}, ${frames} frames` }, own, win);
    const text = el('span', { class: 'search-text', text: 'searching…' });
    const btn = el('button', { type: 'button', text: 'Play side by side', disabled: true });
    const li = el('li', { class: 'search-row', 'data-id': m.id }, el('span', { class: 'search-name', text: `${m.name} (${m.label})` }), bar, text, btn);
    return {
      li,
      show(r) {
        if (typeof r === 'string') {
          text.textContent = `not searched: ${r}`;
          li.classList.add('failed');
          return;
        }
        win.hidden = false;
        win.style.left = `${(100 * r.start) / frames}%`;
        win.style.width = `${(100 * (r.end - r.start)) / frames}%`;
        win.title = `match [${r.start}, ${r.end}), distance ${r.distance.toPrecision(4)}`;
        li.dataset['start'] = String(r.start);
        li.dataset['end'] = String(r.end);
        li.dataset['distance'] = String(r.distance);
        text.textContent = `frames [${r.start}, ${r.end}) · d = ${r.distance.toPrecision(4)}`;
        btn.disabled = false;
        btn.onclick = () => play(q.id, r);
      },
    };
  };

  const search = async () => {
    const q = store.byId(Number(select.value));
    if (!q || q.status !== 'ok') return;
    const others = store.motions.filter((m) => m.status === 'ok' && m.id !== q.id);
    const m = method();
    controller = new AbortController();
    const { signal } = controller;
    run.disabled = true;
    cancel.disabled = false;
    clear(list);
    delete list.dataset['done'];
    const t0 = performance.now();
    let done = 0;
    let failed = 0;
    const rows = new Map(others.map((o) => [o.id, row(q, o)]));
    const settled = new Set<number>();
    for (const r of rows.values()) list.append(r.li);
    status.textContent = `Searching ${q.name} [${q.start}, ${q.end}) in ${others.length} whole files…`;
    try {
      const { curve: presetCurve, unitLength, heading } = await client.call<{ curve: CurveOptions; unitLength: boolean; heading: SearchOptions['heading'] }>(
        'searchCurves',
        [curveOptions(m, 'dp')],
      );
      // Over the preset's joints that the query and every file have (rigs of other tools lack some).
      const { curve: raw, note } = Array.isArray(presetCurve.joints)
        ? await overCommonJoints(client, [q, ...others], presetCurve, presetCurve.joints)
        : { curve: presetCurve, note: null };
      const jointsNote = note ? ` Compared over the ${note.kept} of the preset's ${note.wanted} joints that every motion has; left out: ${note.leftOut}.` : '';
      const options: SearchOptions = { ...alignOptions(m), unitLength, heading, top: 1 };
      // The query is kept in each worker for its files (app.worker.ts searchQuery), handed from
      // the query's worker to the others by transfer: the page never copies it.
      const query = await client.call<Curve>('searchQuery', [q.id, q.start, q.end, raw], { worker: q.worker });
      // A query compared at a handful of samples (the resolution policy, rule 1 of
      // cpp/align/resolution_policy.hpp) cannot tell windows next to each other apart: say so.
      const rate = options.samplesPerSecond ?? (await client.call<PresetInfo>('presetInfo', [options.preset])).dp.align.samplesPerSecond;
      const compared = query.seconds ? Math.floor(query.seconds * rate + 0.5 + 1e-9) + 1 : query.samples;
      const coarse =
        compared < 16 && compared < query.samples
          ? ` The query is compared at only ${compared} sample${compared === 1 ? '' : 's'} (${rate} per second): too few to tell windows next to each other apart; choose a finer Resolution to compare it at more.`
          : '';
      const byWorker = new Map<number, Motion[]>();
      for (const o of others) byWorker.set(o.worker, [...(byWorker.get(o.worker) ?? []), o]);
      const receivers = [...byWorker.keys()].filter((w) => w !== q.worker);
      const buffers = [...new Set([query.grid.buffer, query.rotations.buffer, ...(query.translations ? [query.translations.buffer] : [])])] as ArrayBuffer[];
      // The last receiver takes the buffers (client.size workers: 2 at most, so no copy is made).
      for (const [k, w] of receivers.entries())
        await client.call('setSearchQuery', [query], { worker: w, transfer: k === receivers.length - 1 ? buffers : [] });
      await Promise.all(
        [...byWorker].map(async ([w, ms]) => {
          for (const o of ms) {
            if (signal.aborted) return;
            try {
              const [found] = await client.call<{ start: number; end: number; distance: number }[]>('search', [o.id, raw, options], { worker: w });
              if (found) rows.get(o.id)!.show({ id: o.id, ...found });
              else rows.get(o.id)!.show('no window fits');
            } catch (e) {
              rows.get(o.id)!.show(describeError(e));
              failed++;
            }
            settled.add(o.id);
            done++;
            if (!signal.aborted) status.textContent = `Searching ${q.name}: ${done}/${others.length} files · elapsed ${formatMs(performance.now() - t0)}`;
          }
        }),
      );
      if (signal.aborted) for (const o of others) if (!settled.has(o.id)) rows.get(o.id)!.show('cancelled');
      // Best match first (the rows came in the table's order, as each file was searched); files
      // without a match after them, in the table's order.
      const distance = (li: HTMLElement) => (li.dataset['distance'] === undefined ? Infinity : Number(li.dataset['distance']));
      list.append(...[...rows.values()].map((r) => r.li).sort((a, b) => distance(a) - distance(b)));
      status.textContent = signal.aborted && done < others.length
        ? `Cancelled after ${done}/${others.length} files.`
        : `Done: ${q.name} [${q.start}, ${q.end}) searched in ${others.length - failed} of ${others.length} whole files in ${formatMs(performance.now() - t0)}${failed > 0 ? ` (${failed} could not be searched: see their rows)` : ''}. Best match first. Highlighted: the best window; outlined: each clip's own range. Each window is aligned to the query; the matrix aligns the later clip of a pair to the earlier one, and the DP is not symmetric, so a pair's two numbers can differ by a few percent.${coarse}${jointsNote}`;
      list.dataset['done'] = 'true';
    } catch (e) {
      status.textContent = `Search failed: ${describeError(e)}`;
      // Rows the search never reached said "searching…" for good.
      for (const o of others) if (!settled.has(o.id)) rows.get(o.id)?.show('the search failed (see above)');
    } finally {
      controller = null;
      cancel.disabled = true;
      fill();
    }
  };
  run.addEventListener('click', () => void search());
  cancel.addEventListener('click', () => {
    if (!controller) return;
    controller.abort();
    cancel.disabled = true;
    // A file being searched finishes first (a worker's call cannot be interrupted).
    status.textContent = 'Cancelling: the files being searched now finish first…';
  });
}
