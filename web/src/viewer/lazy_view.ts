// A SkeletonView made only when it is needed: when its container comes near the viewport (the
// viewers sit below the fold; the page fills them with clips as soon as motions are loaded). three.js and a WebGL context made at page start held the main thread there
// (module evaluation of three.js, the renderer's setSize, shader compilation: tasks of 0.4-1.1 s
// wall on a loaded 2-core machine); three.js is loaded by a dynamic import and the view is built
// over several tasks (SkeletonView.create). Calls made before are kept and replayed.
import { whenNearViewport } from '../common/dom';
import type { Clip, SkeletonView } from './skeleton';

export class LazySkeletonView {
  #view: SkeletonView | null = null;
  #making: Promise<void> | null = null;
  #clips: (Clip | null)[] = [];
  #frames: number[] | null = null;
  readonly #container: HTMLElement;
  readonly #onError: (e: unknown) => void;

  /** `onError`: the view could not be made (no WebGL). */
  constructor(container: HTMLElement, onError: (e: unknown) => void) {
    this.#container = container;
    this.#onError = onError;
    whenNearViewport(container, '100px 0px', () => void this.#make());
  }

  #make(): Promise<void> {
    this.#making ??= (async () => {
      try {
        const { SkeletonView } = await import('./skeleton');
        const view = await SkeletonView.create(this.#container);
        this.#view = view;
        view.setClips(...this.#clips);
        if (this.#frames) view.pose(...this.#frames);
      } catch (e) {
        this.#onError(e);
      }
    })();
    return this.#making;
  }

  /** SkeletonView.setClips. */
  setClips(...clips: (Clip | null)[]): void {
    this.#clips = clips;
    this.#frames = null;
    this.#view?.setClips(...clips);
  }

  /** SkeletonView.pose. */
  pose(...frames: number[]): void {
    this.#frames = frames;
    this.#view?.pose(...frames);
  }
}
