// The lieshape demo page: load motions -> distances and chapter-5 analysis -> search in whole
// recordings -> skeleton viewer.
// Heavy work runs off the main thread: parsing/FK/curves/log-signatures/analysis in the app's
// compute workers, distance matrices in the package's DistancePool.
import { createDistancePool, type DistancePool } from 'lieshape';
import { mountAnalysisPanel } from './analysis/panel';
import { ComputeClient } from './compute/client';
import { mountLoadPanel } from './load/panel';
import { MotionStore } from './load/motions';
import { mountSearchPanel } from './search/panel';
import { mountMeanPanel } from './shape/panel';
import { byId } from './common/dom';
import { mountViewer } from './viewer/panel';

const cores = Math.max(1, navigator.hardwareConcurrency || 2);
const client = new ComputeClient(Math.min(2, cores));
// The distance pool (its workers, and the wasm compile on this thread) is made at the first
// Compute or once the page is idle after start-up, not during start-up.
let poolMade: Promise<DistancePool> | null = null;
const pool = () => (poolMade ??= createDistancePool({ size: Math.min(cores, 8) }));
const store = new MotionStore(client);
const load = mountLoadPanel(store);
const analysis = mountAnalysisPanel(store, client, pool);
const viewer = mountViewer(store, client, analysis.method);
analysis.onPick = (a, b, curve) => void viewer.showPair(a, b, 'aligned', curve);
mountSearchPanel(store, client, analysis.method, (q, m) => void viewer.showMatch(q, m.id, m.start, m.end));
mountMeanPanel(byId('mean-panel'), store, client);

// Built-in synthetic samples, so the demo works with no upload (skip with ?empty).
const params = new URLSearchParams(location.search);
const ready = params.has('empty') ? Promise.resolve() : load.loadSamples();
// Test hooks for tests/e2e/robustness.test.mjs (a worker that dies must be replaced).
if (params.has('test-hooks'))
  (window as unknown as { lieshapeTest: object }).lieshapeTest = {
    crashComputeWorker: (k: number) => client.call('crashForTesting', [], { worker: k }),
    crashPoolWorker: async (k: number) => (await pool()).crashWorkerForTesting(k),
    restarts: async () => ({ compute: client.restarts, pool: (await pool()).restarts }),
  };
void ready.then(() => {
  document.body.dataset['ready'] = 'true';
  requestIdleCallback(() => void pool(), { timeout: 5000 });
  if (params.has('autorun')) void analysis.compute();
});
