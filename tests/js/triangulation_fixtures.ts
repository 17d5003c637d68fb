// Hand-made Geometry objects for the triangulation tests (independent of parseGeometry).
import type {
  Curve,
  CurveSample,
  CurveType,
  Domain,
  Geometry,
  GeometryVertex,
  Loop,
  SmoothPiece,
  Vec2,
} from '../../web/lib/geometry/types.js';

export interface Transform {
  scale: number;
  offset: Vec2;
}

const IDENTITY: Transform = { scale: 1, offset: [0, 0] };

export function linePiece(a: Vec2, b: Vec2): SmoothPiece {
  const dx = b[0] - a[0];
  const dy = b[1] - a[1];
  const length = Math.hypot(dx, dy);
  const tangent: Vec2 = [dx / length, dy / length];
  return {
    length,
    evaluate(u: number): CurveSample {
      return { point: [a[0] + u * dx, a[1] + u * dy], tangent, curvature: 0 };
    },
  };
}

/** Arc of centre c, radius r from angle th0 to th1 (radians; th1 < th0 runs clockwise). */
export function arcPiece(c: Vec2, r: number, th0: number, th1: number): SmoothPiece {
  const sweep = th1 - th0;
  const sgn = Math.sign(sweep);
  return {
    length: Math.abs(sweep) * r,
    evaluate(u: number): CurveSample {
      const th = th0 + u * sweep;
      const cs = Math.cos(th);
      const sn = Math.sin(th);
      return { point: [c[0] + r * cs, c[1] + r * sn], tangent: [-sgn * sn, sgn * cs], curvature: sgn / r };
    },
  };
}

/** A piece whose parameter is not proportional to arc length (u -> u^2), to test the sampler. */
export function warpedPiece(p: SmoothPiece): SmoothPiece {
  return {
    length: p.length,
    evaluate(u: number): CurveSample {
      return p.evaluate(u * u);
    },
  };
}

function transformPiece(p: SmoothPiece, t: Transform): SmoothPiece {
  if (t.scale === 1 && t.offset[0] === 0 && t.offset[1] === 0) return p;
  return {
    length: p.length * t.scale,
    evaluate(u: number): CurveSample {
      const e = p.evaluate(u);
      return {
        point: [e.point[0] * t.scale + t.offset[0], e.point[1] * t.scale + t.offset[1]],
        tangent: e.tangent,
        curvature: e.curvature / t.scale,
      };
    },
  };
}

export interface CurveSpec {
  id: string;
  type?: CurveType;
  pieces: SmoothPiece[];
  closed?: boolean;
  size?: number;
}

export interface DomainSpec {
  id: string;
  /** loops[0] outer; each entry a curve id, prefixed by '-' when run reversed */
  loops: string[][];
}

export interface Fixture {
  geometry: Geometry;
  /** exact area of each domain */
  areas: number[];
  /** any curved boundary? */
  curved: boolean;
  /** the target size used by the tests */
  h: number;
  /** uniform size (no small features): edge lengths in [0.5h, 2h] */
  uniform: boolean;
}

export function buildGeometry(name: string, curveSpecs: CurveSpec[], domainSpecs: DomainSpec[], tr: Transform = IDENTITY): Geometry {
  const vertices: { point: Vec2; curves: number[] }[] = [];
  const findVertex = (p: Vec2, tol: number): number => {
    for (let i = 0; i < vertices.length; i++) {
      const q = vertices[i]!.point;
      if (Math.hypot(p[0] - q[0], p[1] - q[1]) <= tol) return i;
    }
    vertices.push({ point: p, curves: [] });
    return vertices.length - 1;
  };
  const curvesT = curveSpecs.map((c) => c.pieces.map((p) => transformPiece(p, tr)));
  // bbox from dense sampling
  let x0 = Infinity,
    y0 = Infinity,
    x1 = -Infinity,
    y1 = -Infinity;
  for (const ps of curvesT) {
    for (const p of ps) {
      for (let i = 0; i <= 256; i++) {
        const q = p.evaluate(i / 256).point;
        x0 = Math.min(x0, q[0]);
        y0 = Math.min(y0, q[1]);
        x1 = Math.max(x1, q[0]);
        y1 = Math.max(y1, q[1]);
      }
    }
  }
  const diagonal = Math.hypot(x1 - x0, y1 - y0);
  const tol = 1e-9 * diagonal;
  const curves: Curve[] = curveSpecs.map((c, index) => {
    const pieces = curvesT[index]!;
    const start = pieces[0]!.evaluate(0).point;
    const end = pieces[pieces.length - 1]!.evaluate(1).point;
    const sv = findVertex(start, tol);
    const ev = c.closed ? sv : findVertex(end, tol);
    vertices[sv]!.curves.push(index);
    if (ev !== sv) vertices[ev]!.curves.push(index);
    return {
      id: c.id,
      index,
      type: c.type ?? (pieces.length > 1 ? 'polyline' : 'line'),
      closed: c.closed ?? false,
      pieces,
      length: pieces.reduce((s, p) => s + p.length, 0),
      startVertex: sv,
      endVertex: ev,
      size: c.size === undefined ? undefined : c.size * tr.scale,
      segments: undefined,
      grading: undefined,
    };
  });
  const byId = new Map(curves.map((c) => [c.id, c]));
  const loopArea = (lcs: { curve: number; reversed: boolean }[]): number => {
    let a = 0;
    for (const lc of lcs) {
      const pieces = curves[lc.curve]!.pieces;
      for (const p of pieces) {
        let prev = p.evaluate(0).point;
        for (let i = 1; i <= 512; i++) {
          const q = p.evaluate(i / 512).point;
          const s = 0.5 * (prev[0] * q[1] - q[0] * prev[1]);
          a += lc.reversed ? -s : s;
          prev = q;
        }
      }
    }
    return a;
  };
  const domains: Domain[] = domainSpecs.map((d, index) => {
    const loops: Loop[] = d.loops.map((ids, li) => {
      const lcs = ids.map((s) => {
        const reversed = s.startsWith('-');
        const c = byId.get(reversed ? s.slice(1) : s);
        if (!c) throw new Error(`fixture ${name}: no curve ${s}`);
        return { curve: c.index, reversed };
      });
      return { curves: lcs, signedArea: loopArea(lcs), indexInDomain: li };
    });
    return { id: d.id, index, loops, size: undefined };
  });
  const gv: GeometryVertex[] = vertices.map((v, index) => ({ index, point: v.point, curves: v.curves }));
  return { name, curves, vertices: gv, domains, bbox: { min: [x0, y0], max: [x1, y1] }, diagonal };
}

/** Polygon of lines through the points (closed), curve ids prefix0, prefix1, ... */
function polygonCurves(prefix: string, pts: Vec2[]): CurveSpec[] {
  return pts.map((p, i) => ({ id: `${prefix}${i}`, pieces: [linePiece(p, pts[(i + 1) % pts.length]!)] }));
}

const deg = Math.PI / 180;

export type FixtureName =
  'square' | 'disk' | 'plate_with_hole' | 'two_domains_shared_curve' | 'wedge10' | 'narrow_gaps' | 'rounded_rect' | 'nested_disk';

export const FIXTURE_NAMES: FixtureName[] = [
  'square',
  'disk',
  'plate_with_hole',
  'two_domains_shared_curve',
  'wedge10',
  'narrow_gaps',
  'rounded_rect',
  'nested_disk',
];

export function makeFixture(name: FixtureName, tr: Transform = IDENTITY): Fixture {
  const s2 = tr.scale * tr.scale;
  const fin = (geometry: Geometry, areas: number[], curved: boolean, uniform: boolean): Fixture => ({
    geometry,
    areas: areas.map((a) => a * s2),
    curved,
    uniform,
    h: geometry.diagonal / 50,
  });
  switch (name) {
    case 'square': {
      const cs = polygonCurves('s', [
        [0, 0],
        [1, 0],
        [1, 1],
        [0, 1],
      ]);
      return fin(buildGeometry(name, cs, [{ id: 'sq', loops: [cs.map((c) => c.id)] }], tr), [1], false, true);
    }
    case 'disk': {
      const cs: CurveSpec[] = [{ id: 'circle', type: 'arc', closed: true, pieces: [arcPiece([0, 0], 1, 0, 2 * Math.PI)] }];
      return fin(buildGeometry(name, cs, [{ id: 'disk', loops: [['circle']] }], tr), [Math.PI], true, true);
    }
    case 'plate_with_hole': {
      const cs = polygonCurves('p', [
        [-1, -1],
        [1, -1],
        [1, 1],
        [-1, 1],
      ]);
      cs.push({ id: 'hole', type: 'arc', closed: true, pieces: [arcPiece([0, 0], 0.4, 0, 2 * Math.PI)] });
      const g = buildGeometry(name, cs, [{ id: 'plate', loops: [['p0', 'p1', 'p2', 'p3'], ['-hole']] }], tr);
      return fin(g, [4 - Math.PI * 0.16], true, true);
    }
    case 'two_domains_shared_curve': {
      // interface arc from (1,0) to (1,1), centre (0.6, 0.5), bulging to the right
      const c: Vec2 = [0.6, 0.5];
      const r = Math.hypot(0.4, 0.5);
      const th = Math.atan2(0.5, 0.4);
      const cs: CurveSpec[] = [
        { id: 'bl', pieces: [linePiece([0, 0], [1, 0])] },
        { id: 'iface', type: 'arc', pieces: [arcPiece(c, r, -th, th)] },
        { id: 'tl', pieces: [linePiece([1, 1], [0, 1])] },
        { id: 'l', pieces: [linePiece([0, 1], [0, 0])] },
        { id: 'br', pieces: [linePiece([1, 0], [2, 0])] },
        { id: 'r', pieces: [linePiece([2, 0], [2, 1])] },
        { id: 'tr', pieces: [linePiece([2, 1], [1, 1])] },
      ];
      // segment area between the chord x=1 and the arc
      const seg = 0.5 * r * r * (2 * th - Math.sin(2 * th));
      const g = buildGeometry(
        name,
        cs,
        [
          { id: 'left', loops: [['bl', 'iface', 'tl', 'l']] },
          { id: 'right', loops: [['br', 'r', 'tr', '-iface']] },
        ],
        tr,
      );
      return fin(g, [1 + seg, 1 - seg], true, true);
    }
    case 'wedge10': {
      const cs = polygonCurves('w', [
        [0, 0],
        [1, 0],
        [Math.cos(10 * deg), Math.sin(10 * deg)],
      ]);
      const area = 0.5 * Math.sin(10 * deg);
      return fin(buildGeometry(name, cs, [{ id: 'wedge', loops: [cs.map((c) => c.id)] }], tr), [area], false, false);
    }
    case 'narrow_gaps': {
      const cs = polygonCurves('p', [
        [0, 0],
        [4, 0],
        [4, 2],
        [0, 2],
      ]);
      const h = Math.hypot(4, 2) / 50;
      const gap = h / 6;
      cs.push({ id: 'h1', type: 'arc', closed: true, pieces: [arcPiece([1.5, 1], 0.5, 0, 2 * Math.PI)] });
      cs.push({ id: 'h2', type: 'arc', closed: true, pieces: [arcPiece([2.5 + gap, 1], 0.5, Math.PI, 3 * Math.PI)] });
      // a hole close to the outer boundary too
      cs.push({ id: 'h3', type: 'arc', closed: true, pieces: [arcPiece([3.5, 0.3 + gap], 0.3, 0, 2 * Math.PI)] });
      const g = buildGeometry(name, cs, [{ id: 'plate', loops: [['p0', 'p1', 'p2', 'p3'], ['-h1'], ['-h2'], ['-h3']] }], tr);
      return fin(g, [8 - 2 * Math.PI * 0.25 - Math.PI * 0.09], true, false);
    }
    case 'rounded_rect': {
      // one closed curve of 8 pieces (lines and quarter arcs); the second line has a warped parameter
      const r = 0.3;
      const w = 2;
      const hh = 1;
      const pieces: SmoothPiece[] = [
        linePiece([r, 0], [w - r, 0]),
        arcPiece([w - r, r], r, -Math.PI / 2, 0),
        warpedPiece(linePiece([w, r], [w, hh - r])),
        arcPiece([w - r, hh - r], r, 0, Math.PI / 2),
        linePiece([w - r, hh], [r, hh]),
        warpedPiece(arcPiece([r, hh - r], r, Math.PI / 2, Math.PI)),
        linePiece([0, hh - r], [0, r]),
        arcPiece([r, r], r, Math.PI, 1.5 * Math.PI),
      ];
      const cs: CurveSpec[] = [{ id: 'rr', type: 'svg', closed: true, pieces }];
      const area = w * hh - (4 - Math.PI) * r * r;
      return fin(buildGeometry(name, cs, [{ id: 'rr', loops: [['rr']] }], tr), [area], true, true);
    }
    case 'nested_disk': {
      const cs = polygonCurves('p', [
        [-1, -1],
        [1, -1],
        [1, 1],
        [-1, 1],
      ]);
      cs.push({ id: 'circle', type: 'arc', closed: true, pieces: [arcPiece([0.1, 0], 0.5, 0, 2 * Math.PI)] });
      const g = buildGeometry(
        name,
        cs,
        [
          { id: 'plate', loops: [['p0', 'p1', 'p2', 'p3'], ['-circle']] },
          { id: 'disk', loops: [['circle']] },
        ],
        tr,
      );
      return fin(g, [4 - Math.PI * 0.25, Math.PI * 0.25], true, true);
    }
  }
}
