// Chain a loop's curves end to end, each in whichever direction fits, and measure
// its signed area. Works on vertex indices (ends already merged within tolerance),
// so "meets" is an exact test and the error can say which two curves do not meet.

import { GeometryError, type LoopCurve, type Vec2 } from './types.js';
import { fmtPoint } from './vec.js';

export interface ChainCurve {
  readonly id: string;
  readonly closed: boolean;
  readonly startVertex: number;
  readonly endVertex: number;
  /** Sum of the pieces' (x dy - y dx) integrals, in the curve's own direction. */
  readonly areaTerm: number;
}

export interface ChainContext {
  readonly curves: readonly ChainCurve[];
  readonly vertexPoints: readonly Vec2[];
  /** e.g. `loop 2 of domain "plate"` */
  readonly loopName: string;
}

type Attempt = { ok: true; curves: LoopCurve[] } | { ok: false; reached: number; message: string };

function tryChain(ctx: ChainContext, ids: readonly number[], firstReversed: boolean): Attempt {
  const cs = ctx.curves;
  const pt = (v: number): string => fmtPoint(ctx.vertexPoints[v]!);
  const first = cs[ids[0]!]!;
  const startV = firstReversed ? first.endVertex : first.startVertex;
  let at = firstReversed ? first.startVertex : first.endVertex;
  const out: LoopCurve[] = [{ curve: ids[0]!, reversed: firstReversed }];
  for (let k = 1; k < ids.length; k++) {
    const prev = cs[ids[k - 1]!]!;
    const c = cs[ids[k]!]!;
    if (c.startVertex === at) {
      out.push({ curve: ids[k]!, reversed: false });
      at = c.endVertex;
    } else if (c.endVertex === at) {
      out.push({ curve: ids[k]!, reversed: true });
      at = c.startVertex;
    } else {
      return {
        ok: false,
        reached: k,
        message:
          `${ctx.loopName} does not close: curve "${prev.id}" ends at ${pt(at)} but curve "${c.id}" ` +
          `runs from ${pt(c.startVertex)} to ${pt(c.endVertex)}`,
      };
    }
  }
  if (at !== startV) {
    const last = cs[ids[ids.length - 1]!]!;
    return {
      ok: false,
      reached: ids.length,
      message: `${ctx.loopName} does not close: curve "${last.id}" ends at ${pt(at)} but curve "${first.id}" starts the loop at ${pt(startV)}`,
    };
  }
  return { ok: true, curves: out };
}

/** Ordered, oriented curves of one loop; throws 'open-loop' naming the gap. */
export function chainLoop(ctx: ChainContext, ids: readonly number[]): LoopCurve[] {
  const cs = ctx.curves;
  if (ids.length === 1) {
    const c = cs[ids[0]!]!;
    if (!c.closed) {
      throw new GeometryError(
        'open-loop',
        `${ctx.loopName} does not close: its only curve "${c.id}" runs from ` +
          `${fmtPoint(ctx.vertexPoints[c.startVertex]!)} to ${fmtPoint(ctx.vertexPoints[c.endVertex]!)}`,
      );
    }
    return [{ curve: ids[0]!, reversed: false }];
  }
  for (const i of ids) {
    if (cs[i]!.closed) {
      throw new GeometryError('open-loop', `${ctx.loopName}: curve "${cs[i]!.id}" is closed and must form a loop on its own`);
    }
  }
  const forward = tryChain(ctx, ids, false);
  if (forward.ok) return forward.curves;
  const backward = tryChain(ctx, ids, true);
  if (backward.ok) return backward.curves;
  // Report the attempt that got further: its gap is the real one.
  throw new GeometryError('open-loop', (backward.reached > forward.reached ? backward : forward).message);
}

/** Half the sum of (x dy - y dx) over the loop: > 0 counter-clockwise. */
export function loopSignedArea(curves: readonly ChainCurve[], loop: readonly LoopCurve[]): number {
  let sum = 0;
  for (const lc of loop) sum += (lc.reversed ? -1 : 1) * curves[lc.curve]!.areaTerm;
  return 0.5 * sum;
}
