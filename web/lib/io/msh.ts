// Gmsh MSH 4.1 ASCII: writer (nodes, quadrangles of 4 or 9 nodes, lines on curves, physical
// groups per domain and per input curve id) and a reader general enough for the
// files Gmsh itself writes (several entity blocks, triangles, lines, points), so the
// benchmark can measure Gmsh's meshes with our own code.
import type { MeshNames, QuadMeshData } from '../quad_mesh.js';
import type { SecondOrderMesh } from './second_order.js';

/** Gmsh element types used here. */
const LINE2 = 1,
  TRIANGLE3 = 2,
  QUAD4 = 3,
  LINE3 = 8,
  QUAD9 = 10,
  POINT1 = 15;
const NODES_PER_TYPE: Record<number, number> = { [LINE2]: 2, [TRIANGLE3]: 3, [QUAD4]: 4, [LINE3]: 3, [QUAD9]: 9, [POINT1]: 1 };

function quoted(name: string): string {
  return `"${name.replace(/"/g, "'")}"`;
}

/**
 * The mesh as MSH 4.1 text. Curve entity i + 1 is curve i; surface d + 1 is domain d.
 * With `second` (second_order.ts), 9-node quads and 3-node lines on the curves.
 */
export function writeMsh(mesh: QuadMeshData, names: MeshNames, second?: SecondOrderMesh): string {
  const positions = second ? second.positions : mesh.positions;
  const n = positions.length / 2;
  const q = mesh.quads.length / 4;
  const out: string[] = ['$MeshFormat', '4.1 0 8', '$EndMeshFormat'];

  const usedCurves = [...new Set(mesh.curveEdgeCurve)].sort((a, b) => a - b);
  const usedDomains = [...new Set(mesh.quadDomain)].sort((a, b) => a - b);
  // Physical tags: curves 1..C, domains 1..D (separate numbering per dimension is allowed).
  out.push('$PhysicalNames', String(usedCurves.length + usedDomains.length));
  for (const c of usedCurves) out.push(`1 ${c + 1} ${quoted(names.curves[c] ?? `curve${c}`)}`);
  for (const d of usedDomains) out.push(`2 ${d + 1} ${quoted(names.domains[d] ?? `domain${d}`)}`);
  out.push('$EndPhysicalNames');

  const boxOf = (vertices: Iterable<number>): string => {
    let minX = Infinity,
      minY = Infinity,
      maxX = -Infinity,
      maxY = -Infinity;
    for (const v of vertices) {
      const x = positions[2 * v]!,
        y = positions[2 * v + 1]!;
      minX = Math.min(minX, x);
      maxX = Math.max(maxX, x);
      minY = Math.min(minY, y);
      maxY = Math.max(maxY, y);
    }
    return `${minX} ${minY} 0 ${maxX} ${maxY} 0`;
  };
  const curveEdges = new Map<number, number[]>();
  usedCurves.forEach((c) => curveEdges.set(c, []));
  mesh.curveEdgeCurve.forEach((c, i) => curveEdges.get(c)!.push(i));
  const domainQuads = new Map<number, number[]>();
  usedDomains.forEach((d) => domainQuads.set(d, []));
  mesh.quadDomain.forEach((d, i) => domainQuads.get(d)!.push(i));

  out.push('$Entities', `0 ${usedCurves.length} ${usedDomains.length} 0`);
  for (const c of usedCurves) {
    const vs = curveEdges.get(c)!.flatMap((e) => [mesh.curveEdges[2 * e]!, mesh.curveEdges[2 * e + 1]!]);
    out.push(`${c + 1} ${boxOf(vs)} 1 ${c + 1} 0`);
  }
  for (const d of usedDomains) {
    const vs = domainQuads.get(d)!.flatMap((k) => Array.from(mesh.quads.subarray(4 * k, 4 * k + 4)));
    out.push(`${d + 1} ${boxOf(vs)} 1 ${d + 1} 0`);
  }
  out.push('$EndEntities');

  // All nodes in one block on the first surface; node tags are vertex index + 1.
  out.push('$Nodes', `1 ${n} 1 ${n}`, `2 ${usedDomains[0]! + 1} 0 ${n}`);
  for (let v = 0; v < n; ++v) out.push(String(v + 1));
  for (let v = 0; v < n; ++v) out.push(`${positions[2 * v]} ${positions[2 * v + 1]} 0`);
  out.push('$EndNodes');

  const lineCount = mesh.curveEdgeCurve.length;
  out.push('$Elements', `${usedCurves.length + usedDomains.length} ${lineCount + q} 1 ${lineCount + q}`);
  let tag = 1;
  for (const c of usedCurves) {
    const edges = curveEdges.get(c)!;
    out.push(`1 ${c + 1} ${second ? LINE3 : LINE2} ${edges.length}`);
    for (const e of edges)
      out.push(
        second
          ? `${tag++} ${second.curveEdges[3 * e]! + 1} ${second.curveEdges[3 * e + 1]! + 1} ${second.curveEdges[3 * e + 2]! + 1}`
          : `${tag++} ${mesh.curveEdges[2 * e]! + 1} ${mesh.curveEdges[2 * e + 1]! + 1}`,
      );
  }
  const per = second ? 9 : 4;
  const cells = second ? second.quads : mesh.quads;
  for (const d of usedDomains) {
    const quads = domainQuads.get(d)!;
    out.push(`2 ${d + 1} ${second ? QUAD9 : QUAD4} ${quads.length}`);
    for (const k of quads) out.push(`${tag++} ${Array.from(cells.subarray(per * k, per * k + per), (v) => v + 1).join(' ')}`);
  }
  out.push('$EndElements');
  return out.join('\n') + '\n';
}

export interface MshElementBlock {
  dim: number;
  entity: number;
  type: number;
  /** Node indices (0-based, into MshMesh.positions), NODES_PER_TYPE[type] per element. */
  nodes: Uint32Array;
}

export interface MshMesh {
  positions: Float64Array;
  physicalNames: { dim: number; tag: number; name: string }[];
  /** Physical tags of each entity, keyed "dim:tag". */
  entityPhysicals: Map<string, number[]>;
  blocks: MshElementBlock[];
}

export class MshFormatError extends Error {
  constructor(message: string) {
    super(`msh: ${message}`);
    this.name = 'MshFormatError';
  }
}

/** Read an MSH 4.1 ASCII file. */
export function readMsh(text: string): MshMesh {
  const lines = text.split(/\r?\n/);
  let i = 0;
  const next = (): string => {
    if (i >= lines.length) throw new MshFormatError('unexpected end of file');
    return lines[i++]!.trim();
  };
  const numbers = (): number[] => next().split(/\s+/).map(Number);
  const positions: number[] = [];
  const tagToIndex = new Map<number, number>();
  const physicalNames: MshMesh['physicalNames'] = [];
  const entityPhysicals = new Map<string, number[]>();
  const blocks: MshElementBlock[] = [];
  let sawFormat = false;
  while (i < lines.length) {
    const section = lines[i++]!.trim();
    if (section === '') continue;
    if (section === '$MeshFormat') {
      const [version, binary] = numbers();
      if (version === undefined || Math.floor(version) !== 4 || binary !== 0) throw new MshFormatError('only MSH 4.x ASCII is supported');
      sawFormat = true;
    } else if (section === '$PhysicalNames') {
      const count = numbers()[0]!;
      for (let k = 0; k < count; ++k) {
        const m = /^(\d+)\s+(-?\d+)\s+"(.*)"$/.exec(next());
        if (!m) throw new MshFormatError(`bad physical name line ${i}`);
        physicalNames.push({ dim: Number(m[1]), tag: Number(m[2]), name: m[3]! });
      }
    } else if (section === '$Entities') {
      const counts = numbers();
      for (let dim = 0; dim < 4; ++dim)
        for (let k = 0; k < counts[dim]!; ++k) {
          const f = numbers();
          // point: tag x y z nPhys phys...; others: tag 6 box values nPhys phys... nBound bound...
          const physStart = dim === 0 ? 4 : 7;
          const nPhys = f[physStart]!;
          entityPhysicals.set(`${dim}:${f[0]}`, f.slice(physStart + 1, physStart + 1 + nPhys));
        }
    } else if (section === '$Nodes') {
      const [numBlocks] = numbers();
      for (let b = 0; b < numBlocks!; ++b) {
        const [, , parametric, count] = numbers();
        if (parametric) throw new MshFormatError('parametric nodes are not supported');
        const tags: number[] = [];
        for (let k = 0; k < count!; ++k) tags.push(numbers()[0]!);
        for (const tag of tags) {
          const [x, y] = numbers();
          tagToIndex.set(tag, positions.length / 2);
          positions.push(x!, y!);
        }
      }
    } else if (section === '$Elements') {
      const [numBlocks] = numbers();
      for (let b = 0; b < numBlocks!; ++b) {
        const [dim, entity, type, count] = numbers() as [number, number, number, number];
        const per = NODES_PER_TYPE[type];
        if (per === undefined) throw new MshFormatError(`element type ${type} is not supported`);
        const nodes = new Uint32Array(per * count);
        for (let k = 0; k < count; ++k) {
          const f = numbers();
          for (let j = 0; j < per; ++j) {
            const index = tagToIndex.get(f[1 + j]!);
            if (index === undefined) throw new MshFormatError(`element ${f[0]} refers to unknown node ${f[1 + j]}`);
            nodes[per * k + j] = index;
          }
        }
        blocks.push({ dim, entity, type, nodes });
      }
    }
    // Skip to the end of the section (also for sections we do not read).
    const end = '$End' + section.slice(1);
    while (i < lines.length && lines[i]!.trim() !== end) ++i;
    ++i;
  }
  if (!sawFormat) throw new MshFormatError('no $MeshFormat section');
  return { positions: new Float64Array(positions), physicalNames, entityPhysicals, blocks };
}

/** All elements of one Gmsh type, concatenated. */
export function mshElements(mesh: MshMesh, type: number): Uint32Array {
  const parts = mesh.blocks.filter((b) => b.type === type).map((b) => b.nodes);
  const out = new Uint32Array(parts.reduce((s, p) => s + p.length, 0));
  let o = 0;
  for (const p of parts) {
    out.set(p, o);
    o += p.length;
  }
  return out;
}

export const MSH_TYPES = { LINE2, TRIANGLE3, QUAD4, LINE3, QUAD9, POINT1 } as const;
