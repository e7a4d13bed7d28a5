// Teaching page: the thesis's method step by step, computed live in a Web Worker with the same
// wasm core as the demo. Sections: synthetic curves and warps (3.31-3.40), the DP cost grid with
// the optimal path and the depth-m neighbourhood (3.24-3.30, Fig. 3.1-3.2), phi-hat against phi,
// the curves in 3-D (Three.js: moving frames, rigid bodies, SRVT arrows), the DP stepped through
// node by node,
// Lyndon words and Witt dimensions (Tables 4.1-4.2, 4.29-4.30), a path's signature to its Lyndon
// coordinates step by step (4.6-4.9, 4.19, the Levy area), chapter 3's experiments, exercises.
import { ComputeClient, describeError } from '../compute/client';
import { byId, el } from '../common/dom';
import { mountDpSteps } from './dp-steps';
import { mountExercises } from './exercises';
import { addFigureExports } from './export';
import { mountExperiments } from './experiments';
import { mountFrames3d } from './frames3d';
import { mountLyndon } from './lyndon';
import { mountSignatureSteps } from './signature-steps';
import { mountSynthetic } from './synthetic';
import { nextTask } from '../common/tasks';
import { mountTruncation } from './truncation';

const client = new ComputeClient(1);
const root = byId('teaching');

const intro = el(
  'article',
  { class: 'teach' },
  el('h2', { text: 'How lieshape compares motions' }),
  el('p', {
    text:
      'A motion is a curve c: [0, 1] → G in a Lie group G = SO(3)ⁿ (joint rotations) or SE(3)ⁿ (joint poses). Its shape is what remains after removing the start point (right translation, 2.15) and the parameterisation (the speed at which it is traversed). The square-root velocity transform R(c) = η/√|η| of the right logarithmic derivative η (3.4, 3.8) turns reparameterisation c ∘ φ into the action (q ∘ φ)√φ′ on L², so the shape distance d_S(c₁, c₂) = inf_φ ‖R(c₁) − R(c₂ ∘ φ)‖ (2.18) is found by optimising over warps φ — here by dynamic programming on a grid (Algorithm 1). The alternative, the log-signature, summarises a curve by iterated integrals (chapter 4); built from the increments of the curve (4.13) it does not depend on the parameterisation of the underlying continuous curve (sampled curves agree up to the sampling), while the thesis code’s variant, which takes the velocities η_k as path points, does (section 1 shows both numbers).',
  }),
);
root.append(intro);
// Values in the address that could not be used: named here, each replaced by its default (url-state.ts).
root.append(el('aside', { class: 'problems', id: 'url-notes', role: 'status', hidden: true }, el('p', { text: 'Some settings in the address could not be used:' }), el('ul')));

const fail = (where: HTMLElement) => (e: unknown) => where.append(el('p', { class: 'problems', role: 'alert', text: describeError(e) }));
const syn = el('div');
const frames = el('div');
const steps = el('div');
const lyn = el('div');
const sig = el('div');
const exp = el('div');
const trunc = el('div');
const exercises = el('div');
root.append(syn, frames, steps, lyn, sig, exp, trunc, exercises);
root.append(
  el(
    'article',
    { class: 'teach', id: 'chapter5-section' },
    el('h2', { text: '9. Chapter 5 on your own clips (Table 5.2)' }),
    el(
      'p',
      {},
      'Motion-capture clips (AMC with their ASF, or BVH) dropped into the ',
      el('a', { href: './index.html', text: 'demo' }),
      ' are compared by both methods of this page, whole files by default. Its Analysis table gives, for the DP and the log-signature matrices, raw and reduced by StandardScaler → PCA(4) → cosine (5.1), the silhouette of the true labels and of a k-medoids clustering (5.7) and the adjusted Rand index, with the thesis’s Table 5.2 in the column beside. Table 5.2 (k-medoids silhouettes, raw / reduced: 0.115 / 0.791 for the DP, 0.072 / 0.751 for the log-signature) was computed on the thesis’s 44 CMU motions (thesis 5.1, Table B.1), not on 35. Only 35 of those motions are available; on them the thesis’s own distance matrices give silhouettes of the true labels of 0.147 / 0.796 (DP, depth 10) and 0.091 / 0.510 (log-signature, level 3), recomputed by this project — the baseline to compare a 35-clip result with. Without files it runs on 12 synthetic motions built into the page.',
    ),
  ),
);
// The state lives in the fragment (url-state.ts): a fragment edited by hand, or Back/Forward to
// another one, is read afresh (the page's own updates use replaceState and fire no hashchange).
window.addEventListener('hashchange', () => location.reload());
// Each section builds its DOM (and sends its first jobs to the worker) in a task of its own, so
// that the page paints and responds between sections instead of in one long task.
const sections: [(root: HTMLElement, client: ComputeClient) => Promise<void>, HTMLElement][] = [
  [mountSynthetic, syn], [mountFrames3d, frames], [mountDpSteps, steps], [mountLyndon, lyn],
  [mountSignatureSteps, sig], [mountExperiments, exp], [mountTruncation, trunc], [mountExercises, exercises],
];
void (async () => {
  const mounted: Promise<void>[] = [];
  for (const [mount, where] of sections) {
    mounted.push(mount(where, client).catch(fail(where)));
    await nextTask();
  }
  // Every figure can be exported once its section is built.
  await Promise.allSettled(mounted);
  addFigureExports(root);
})();
