// What each curve builder hands back: the curve's smooth pieces and whether it closes.

import type { CurveType } from './types.js';
import type { PieceImpl } from './piece.js';

export interface CurveShape {
  readonly type: CurveType;
  readonly closed: boolean;
  /** Consecutive pieces; joints between them are corners. */
  readonly pieces: readonly PieceImpl[];
}

/** Everything a builder needs besides its own data. */
export interface BuildContext {
  /** Points closer than this are the same point (1e-9 x the input's extent). */
  readonly tol: number;
  /** A vertex turning more than this (radians) is a corner. */
  readonly cornerRad: number;
  /**
   * Segments of polylines and svg paths shorter than this (SMALL_FEATURE_RELATIVE x
   * the extent) are merged into their neighbours; 0 keeps them.
   */
  readonly featureTol?: number;
}
