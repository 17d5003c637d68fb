// Multi-block structured output (`--out FILE.p3d`): every structured grid of the
// mesh (a four-sided block's grid, a pattern block's sub-grids, a boundary layer's
// strips: boundary_layer/layer_strip.ts) as one block of a
// Plot3D grid file (ASCII, multi-block, 3D form with k = 1 and z = 0, which the usual
// readers take: first the block count, then "i j 1" per block, then per block all x,
// all y, all z with i running fastest), and beside it (FILE.p3d.json) each block's
// layout block and domain and, per side, the blocks across it: which block and side,
// which stretch of nodes, and whether the shared nodes run the same way or reversed.
// Sides: 0 is j = 0 (i rising), 1 is i = imax (j rising), 2 is j = jmax (i falling),
// 3 is i = 0 (j falling): counter-clockwise, as the quads are.
import type { CoreQuadMesh } from '../core/session.js';
import type { MeshResult } from '../mesher.js';

export interface StructuredGrid {
  /** The layout block it meshes (part of). */
  block: number;
  domain: number;
  /** Segments along i and j. */
  M: number;
  N: number;
  /** (M + 1)(N + 1) mesh vertex indices, node (i, j) at j (M + 1) + i. */
  nodes: Uint32Array;
}

export interface GridNeighbour {
  /** The other grid (index into the file's blocks) and its side. */
  grid: number;
  side: number;
  /** The stretch of this side's nodes (from < to, indices along the side) it shares, and the other side's. */
  from: number;
  to: number;
  otherFrom: number;
  otherTo: number;
  /** 'reversed' when the other side runs the shared nodes the other way (the usual case: both grids are counter-clockwise). */
  orientation: 'same' | 'reversed';
}

export interface Plot3dBlocks {
  blocks: { grid: number; block: number; domain: number; size: [number, number]; neighbours: GridNeighbour[][] }[];
}

export function structuredGrids(
  q: Pick<CoreQuadMesh, 'gridBlock' | 'gridSize' | 'gridNodes' | 'gridNodeOffsets' | 'blockGrids'>,
): StructuredGrid[] {
  const out: StructuredGrid[] = [];
  for (let g = 0; g < q.gridBlock.length; ++g) {
    const block = q.gridBlock[g]!;
    out.push({
      block,
      domain: q.blockGrids[block]?.domain ?? -1,
      M: q.gridSize[2 * g]!,
      N: q.gridSize[2 * g + 1]!,
      nodes: q.gridNodes.subarray(q.gridNodeOffsets[g]!, q.gridNodeOffsets[g + 1]!),
    });
  }
  return out;
}

/** Every structured grid of a result: the blocks' (structuredGrids), then the boundary layers' strips. */
export function meshGrids(result: Pick<MeshResult, 'quads' | 'layerGrids'>): StructuredGrid[] {
  return [...structuredGrids(result.quads), ...(result.layerGrids ?? [])];
}

/** The nodes along side `side` of grid `g`, counter-clockwise. */
export function gridSide(g: StructuredGrid, side: number): number[] {
  const at = (i: number, j: number): number => g.nodes[j * (g.M + 1) + i]!;
  const out: number[] = [];
  if (side === 0) for (let i = 0; i <= g.M; ++i) out.push(at(i, 0));
  else if (side === 1) for (let j = 0; j <= g.N; ++j) out.push(at(g.M, j));
  else if (side === 2) for (let i = g.M; i >= 0; --i) out.push(at(i, g.N));
  else for (let j = g.N; j >= 0; --j) out.push(at(0, j));
  return out;
}

export function writePlot3d(positions: Float64Array, grids: readonly StructuredGrid[]): string {
  const out: string[] = [String(grids.length)];
  for (const g of grids) out.push(`${g.M + 1} ${g.N + 1} 1`);
  for (const g of grids) {
    for (const axis of [0, 1]) out.push(Array.from(g.nodes, (v) => String(positions[2 * v + axis])).join(' '));
    out.push(Array.from(g.nodes, () => '0').join(' '));
  }
  return out.join('\n') + '\n';
}

export function plot3dNeighbours(grids: readonly StructuredGrid[]): Plot3dBlocks {
  // Every grid-side edge by its two vertices: which (grid, side, position) runs it.
  const key = (a: number, b: number): string => (a < b ? `${a},${b}` : `${b},${a}`);
  const runs = new Map<string, { grid: number; side: number; at: number; forward: boolean }[]>();
  const sides = grids.map((g) => [0, 1, 2, 3].map((s) => gridSide(g, s)));
  sides.forEach((four, grid) =>
    four.forEach((nodes, side) => {
      for (let k = 0; k + 1 < nodes.length; ++k) {
        const a = nodes[k]!,
          b = nodes[k + 1]!;
        const list = runs.get(key(a, b)) ?? [];
        list.push({ grid, side, at: k, forward: a < b });
        runs.set(key(a, b), list);
      }
    }),
  );
  const blocks: Plot3dBlocks['blocks'] = grids.map((g, grid) => ({
    grid,
    block: g.block,
    domain: g.domain,
    size: [g.M, g.N],
    neighbours: [[], [], [], []],
  }));
  sides.forEach((four, grid) =>
    four.forEach((nodes, side) => {
      let open: GridNeighbour | undefined;
      for (let k = 0; k + 1 < nodes.length; ++k) {
        const here = runs.get(key(nodes[k]!, nodes[k + 1]!))!;
        const me = here.find((r) => r.grid === grid && r.side === side && r.at === k)!;
        const other = here.find((r) => r !== me);
        if (!other) {
          open = undefined;
          continue;
        }
        const orientation = other.forward === me.forward ? 'same' : 'reversed';
        const otherFrom = orientation === 'same' ? other.at : other.at + 1,
          otherTo = orientation === 'same' ? other.at + 1 : other.at;
        if (
          open &&
          open.grid === other.grid &&
          open.side === other.side &&
          open.orientation === orientation &&
          open.otherTo === otherFrom
        ) {
          open.to = k + 1;
          open.otherTo = otherTo;
          continue;
        }
        open = { grid: other.grid, side: other.side, from: k, to: k + 1, otherFrom, otherTo, orientation };
        blocks[grid]!.neighbours[side]!.push(open);
      }
    }),
  );
  return { blocks };
}

/** Reads the files writePlot3d writes (for tests): per block its dimensions and coordinates. */
export function readPlot3d(text: string): { ni: number; nj: number; x: Float64Array; y: Float64Array }[] {
  const t = text
    .split(/\s+/)
    .filter((s) => s.length > 0)
    .map(Number);
  let i = 0;
  const n = t[i++]!;
  const dims: [number, number, number][] = [];
  for (let b = 0; b < n; ++b) dims.push([t[i++]!, t[i++]!, t[i++]!]);
  return dims.map(([ni, nj, nk]) => {
    const count = ni * nj * nk;
    const x = Float64Array.from(t.slice(i, i + count));
    const y = Float64Array.from(t.slice(i + count, i + 2 * count));
    i += 3 * count;
    return { ni, nj, x, y };
  });
}
