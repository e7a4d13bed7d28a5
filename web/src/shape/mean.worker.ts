// The elastic-mean worker: one lieshape instance computing a class's Karcher mean, its multiple
// alignment and elastic PCA (Lieshape.elasticMean / elasticModes), posting progress after every alignment, and the
// skeleton poses of the mean and mode curves. The page cancels a run by terminating the worker.
import { createLieshape, type Curve, type ElasticMeanOptions } from 'lieshape';
import { readText, UnreadableFile } from '../compute/file_text';
import { transferables } from '../compute/transfer';

export type MeanRequest =
  | { type: 'run'; curves: Curve[]; options: Omit<ElasticMeanOptions, 'progress'> }
  | { type: 'pose'; key: string; asf: Blob; asfName: string; curve: Curve; joints: 'thesis' | string[]; frames: number };

const scope = self as unknown as { postMessage(m: unknown, transfer?: Transferable[]): void; onmessage: ((ev: MessageEvent<MeanRequest>) => void) | null };
const ready = createLieshape();

scope.onmessage = async (ev) => {
  const req = ev.data;
  try {
    const ls = await ready;
    if (req.type === 'run') {
      const progress = (iteration: number, done: number, total: number) => scope.postMessage({ type: 'progress', iteration, done, total });
      const pca = req.curves.length >= 2 ? { components: Math.min(3, req.curves.length - 1), steps: [-2, 0, 2] } : null;
      const result = pca
        ? (({ mean, pca: modes }) => ({ type: 'result', mean, pca: modes }))(ls.elasticModes(req.curves, { ...req.options, progress }, pca))
        : { type: 'result', mean: ls.elasticMean(req.curves, { ...req.options, progress }), pca: null };
      // Transferred: the members' aligned curves of long clips are tens of MB (transfer.ts).
      scope.postMessage(result, transferables(result));
    } else {
      const times = Float64Array.from({ length: req.frames }, (_, k) => k / Math.max(1, req.frames - 1));
      const positions = ls.skeletonFromRotationCurve({ asf: readText(req.asf).text, asfFile: req.asfName }, req.curve, { joints: req.joints, times });
      scope.postMessage({ type: 'pose', key: req.key, positions }, [positions.buffer as ArrayBuffer]);
    }
  } catch (e) {
    const message = e instanceof Error ? e.message : String(e);
    scope.postMessage({ type: 'error', message: e instanceof UnreadableFile && req.type === 'pose' ? `${req.asfName}: ${message}` : message });
  }
};
