// Geometric corners of the input (paper section 3.3): the C0 points of each domain
// boundary, found from the exact curves, with the interior angle on the domain's
// side. Concave corners (interior angle > 180 degrees) start separatrices later.
import type { Geometry, Loop, Vec2 } from '../geometry/types.js';

export interface GeometricCorner {
  point: Vec2;
  domain: number;
  /** Interior angle on the domain's side, degrees, in (0, 360). */
  angleDeg: number;
  concave: boolean;
}

/** Turning angles below this are smooth joints, not corners (degrees). */
export const SMOOTH_JOINT_TOLERANCE_DEG = 1;

interface DirectedPiece {
  startTangent: Vec2;
  endTangent: Vec2;
  startPoint: Vec2;
}

/**
 * The smooth pieces of a loop in running order, or in the opposite order when
 * `reverseLoop` (the curves taken last to first, each run the other way). The order is
 * reversed once, here: reversing the finished list as well (as an earlier version did)
 * put every piece back in its forward place with flipped tangents, and a clockwise
 * L-shape got five concave corners instead of one.
 */
function directedPieces(geometry: Geometry, loop: Loop, reverseLoop: boolean): DirectedPiece[] {
  const pieces: DirectedPiece[] = [];
  const uses = reverseLoop ? [...loop.curves].reverse() : loop.curves;
  for (const use of uses) {
    const curve = geometry.curves[use.curve]!;
    const reversed = use.reversed !== reverseLoop;
    const ordered = reversed ? [...curve.pieces].reverse() : curve.pieces;
    for (const piece of ordered) {
      const a = piece.evaluate(reversed ? 1 : 0);
      const b = piece.evaluate(reversed ? 0 : 1);
      const flip = (t: Vec2): Vec2 => (reversed ? [-t[0], -t[1]] : t);
      pieces.push({ startTangent: flip(a.tangent), endTangent: flip(b.tangent), startPoint: a.point });
    }
  }
  return pieces;
}

function signedTurn(from: Vec2, to: Vec2): number {
  return Math.atan2(from[0] * to[1] - from[1] * to[0], from[0] * to[0] + from[1] * to[1]);
}

/** Every C0 corner of every domain, with its interior angle. */
export function findGeometricCorners(geometry: Geometry): GeometricCorner[] {
  const corners: GeometricCorner[] = [];
  for (const domain of geometry.domains) {
    for (const loop of domain.loops) {
      // Run every loop with the domain on its left: outer CCW, holes CW.
      const wantCounterClockwise = loop.indexInDomain === 0;
      const reverseLoop = loop.signedArea > 0 !== wantCounterClockwise;
      const pieces = directedPieces(geometry, loop, reverseLoop);
      for (let i = 0; i < pieces.length; ++i) {
        const incoming = pieces[(i + pieces.length - 1) % pieces.length]!;
        const outgoing = pieces[i]!;
        const turn = signedTurn(incoming.endTangent, outgoing.startTangent);
        const turnDeg = (turn * 180) / Math.PI;
        if (Math.abs(turnDeg) < SMOOTH_JOINT_TOLERANCE_DEG) continue;
        const angleDeg = 180 - turnDeg;
        corners.push({ point: outgoing.startPoint, domain: domain.index, angleDeg, concave: angleDeg > 180 });
      }
    }
  }
  return corners;
}
