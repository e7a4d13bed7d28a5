/**
 * Subsequence search: where a query curve occurs inside a long recording (open-begin /
 * open-end elastic alignment).
 *
 * The distance of a found window is the pairwise distance {@link Lieshape.align} gives for the
 * query and the window cut out as its own curve (grid rescaled to [0, 1]; with `unitLength` both
 * rescaled to unit SRVT length first, as the `default` motion preset does). Curves with a
 * duration (`seconds`) are searched at the resolution policy's `samplesPerSecond` when that is
 * below their own rate (never above it), and the window (its share of the recording's duration)
 * and the query are compared under the policy; `start` / `end` are always samples of the
 * recording as given (cpp/align/search_resolution.hpp). Reached through
 * {@link Lieshape.searchSubsequence}.
 * @module
 */
import { checked, describeValue, invalid, LieshapeError } from './errors.js';
import { attached, type Curve } from './curve.js';
import { type AlignOptions, ALIGN_OPTION_NAMES, checkOptions, type PresetName } from './options.js';
import { presetInfo } from './preset.js';
import type { RawModule } from './raw.js';

/** Options of {@link Lieshape.searchSubsequence}: the pairwise alignment's (a `preset` included) plus these. */
export interface SearchOptions extends Omit<AlignOptions, 'aligned'> {
  /** Compare unit-SRVT-length curves (the `default` motion preset does). Default: the `preset`'s, else false. */
  unitLength?: boolean;
  /**
   * Number of best non-overlapping windows (>= 1). Default 1. Best among the windows compared (the
   * open DP's top + 2 by its score, each compared as its own clip): copies are always found, but
   * where a recording holds none, a larger `top` can find a window closer than `top: 1`'s.
   */
  top?: number;
  /**
   * The root's heading (its rotation about the vertical), through the curves' `rootFactor`:
   * 'initial' compares the query and each window each with its own heading at its first sample
   * removed (as `lieshape distances` compares clips under the `default` preset) and searches both
   * curves with every step seen from the root's heading at the step's first sample, so a copy facing another way
   * is found as one facing the same way (cpp/study/motion_search.hpp); 'per-frame' removes it at
   * every sample; 'keep' compares the curves as they are. Default: the `preset`'s for curves
   * with a `rootFactor` (motion curves), else 'keep'; only one of the two curves with a
   * `rootFactor` is an error.
   */
  heading?: 'keep' | 'initial' | 'per-frame';
}

/** One window of the recording that matches the query. */
export interface SubsequenceMatch {
  /** First sample of the window in the recording (zero-based). */
  start: number;
  /** One past its last sample (end-exclusive). */
  end: number;
  /** Pairwise shape distance of the query and the window as its own curve. */
  distance: number;
  /** The open DP's score of the window (smaller is better). */
  score: number;
  /** The query's grid and phi there: phi maps the query's [0, 1] onto the window's [0, 1]. */
  grid: Float64Array;
  phi: Float64Array;
}

/** Names of the search options. @internal */
export const SEARCH_OPTION_NAMES: readonly string[] = Object.freeze([
  ...ALIGN_OPTION_NAMES.filter((n) => n !== 'aligned'),
  'unitLength',
  'top',
  'heading',
]);

const HEADINGS: readonly string[] = ['keep', 'initial', 'per-frame'] satisfies readonly NonNullable<SearchOptions['heading']>[];

/**
 * A copy of the search options, checked by name and by the type of the search's own options (the
 * alignment options' values are the core's to check). @internal
 */
export function checkSearchOptions(options: SearchOptions | undefined): Record<string, unknown> {
  const o = checkOptions(options, SEARCH_OPTION_NAMES, 'search option');
  const top = o['top'] ?? 1;
  if (typeof top !== 'number' || !Number.isInteger(top) || top < 1) invalid(`search option 'top' must be an integer >= 1, got ${describeValue(top)}`);
  if (o['unitLength'] !== undefined && typeof o['unitLength'] !== 'boolean')
    invalid(`search option 'unitLength' must be true or false, got ${describeValue(o['unitLength'])}`);
  const heading = o['heading'];
  if (heading !== undefined && (typeof heading !== 'string' || !HEADINGS.includes(heading)))
    invalid(`unknown heading option ${typeof heading === 'string' ? `'${heading}'` : describeValue(heading)}: search option 'heading' is 'keep', 'initial' or 'per-frame'`);
  return o;
}

/** Refuses a curve rescaled to unit length as a whole (the search rescales each window). @internal */
export function checkSearchCurve(c: Curve, what: 'query' | 'recording'): void {
  if (c !== null && typeof c === 'object' && c.unitLength === true)
    invalid(
      `the ${what} curve was rescaled to unit length as a whole (a preset's curve from MocapClip.curve), but the search ` +
        'rescales the query and each window on its own: build both with MocapClip.searchCurve({ preset })',
    );
}

type SearchRaw = RawModule & { searchSubsequence(q: Curve, r: Curve, o: object): SubsequenceMatch[] | undefined };

/** {@link Lieshape.searchSubsequence}. @internal */
export function searchSubsequence(r: RawModule, query: Curve, recording: Curve, options?: SearchOptions): SubsequenceMatch[] {
  if (typeof r['searchSubsequence'] !== 'function')
    throw new LieshapeError('InvalidArgument', 'this lieshape build has no subsequence search');
  attached(query, 'query');
  attached(recording, 'recording');
  const o = checkSearchOptions(options);
  // A preset's unitLength is the search's: it rescales the query and each window itself.
  if (o['unitLength'] === undefined && o['preset'] !== undefined) o['unitLength'] = presetInfo(r, o['preset'] as PresetName).dp.unitLength;
  checkSearchCurve(query, 'query');
  checkSearchCurve(recording, 'recording');
  // The heading goes through the curves' root factor (MocapClip.curve sets it); a preset's applies
  // to curves that have one.
  const given = o['heading'];
  let heading = given ?? (o['preset'] !== undefined ? presetInfo(r, o['preset'] as PresetName).dp.heading : 'keep');
  if (heading !== 'keep') {
    const rq = query?.rootFactor, rr = recording?.rootFactor;
    const how =
      "curves whose joints include the root: MocapClip.searchCurve({ preset: 'default' }), or MocapClip.curve with " +
      "joints that include 'root' (the thesis's slots have none; a curve rebuilt with so3Curve loses it)";
    if (rq === undefined && rr === undefined) {
      // Curves that are not motion curves (no root): the preset's heading does not apply.
      if (given !== undefined) invalid(`search option heading '${String(given)}' needs ${how}`);
      heading = 'keep';
    } else if (rq === undefined || rr === undefined) {
      invalid(
        `the ${rq === undefined ? 'query' : 'recording'} curve has no rootFactor but the ` +
          `${rq === undefined ? 'recording' : 'query'} has one, so heading '${String(heading)}' cannot be removed from both: build both as ${how}`,
      );
    } else if (!Number.isInteger(rq) || !Number.isInteger(rr) || rq < 0 || rr < 0) {
      invalid(`rootFactor must be a factor index (an integer >= 0), got ${describeValue(rq)} on the query and ${describeValue(rr)} on the recording`);
    } else if (rq !== rr && query.group === recording.group && query.factors === recording.factors) {
      invalid(`the query's root is factor ${rq} and the recording's factor ${rr}: build both curves with the same joints`);
    } else {
      o['rootFactor'] = rq;  // curves of different groups or sizes: the core names that mismatch
    }
  }
  o['heading'] = heading;
  const raw = r as SearchRaw;
  return checked(raw, raw.searchSubsequence(query, recording, o));
}
