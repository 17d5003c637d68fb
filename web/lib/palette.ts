// The colours of every picture crossquad draws, in one place: the viewer's layers
// (web/viewer), the CLI's and the library's SVG writer (io/svg.ts) and the demo's
// export. Plain strings and numbers, no DOM and no three.js, so the library and the CLI
// use it without the viewer.

/** One pale fill per domain, cycled. */
export const DOMAIN_COLOURS = ['#cfe2f3', '#f4cccc', '#d9ead3', '#fff2cc', '#d9d2e9', '#fce5cd', '#d0e0e3', '#ead1dc'] as const;

export const COLOURS = {
  background: '#ffffff',
  triangleEdge: '#9a9a9a',
  boundary: '#111111',
  vector: '#1b7f79',
  cross: '#263238',
  valence3: '#d62728',
  valence5: '#1f5fd6',
  concaveCorner: '#ff9f1c',
  separatrix: '#e8590c',
  mirrorAxis: '#00897b',
  blockEdge: '#222222',
  quadEdge: '#3a3a3a',
  sketch: '#7b1fa2',
  sketchDraft: '#c2185b',
  handle: '#ffffff',
  handleRing: '#7b1fa2',
  inverted: '#ff00ff',
} as const;

/** One pastel colour per block, cycled (distinct neighbours are likely, not guaranteed). */
export const BLOCK_COLOURS = [
  '#8dd3c7',
  '#ffffb3',
  '#bebada',
  '#fb8072',
  '#80b1d3',
  '#fdb462',
  '#b3de69',
  '#fccde5',
  '#d9d9d9',
  '#bc80bd',
  '#ccebc5',
  '#ffed6f',
  '#a6cee3',
  '#b2df8a',
  '#fdbf6f',
  '#cab2d6',
];

export function domainColour(domain: number): string {
  return DOMAIN_COLOURS[((domain % DOMAIN_COLOURS.length) + DOMAIN_COLOURS.length) % DOMAIN_COLOURS.length]!;
}

export function blockColour(block: number): string {
  // A stride through the palette so that consecutive block numbers differ strongly.
  return BLOCK_COLOURS[(block * 7) % BLOCK_COLOURS.length]!;
}

/** COLOURS.inverted as RGB in [0, 1]. */
const INVERTED_RGB: [number, number, number] = [1, 0, 1];

/** Stops of the scaled Jacobian colour map on [0, 1] (red = bad, green-blue = good). */
const JACOBIAN_STOPS: [number, [number, number, number]][] = [
  [0.0, [0.85, 0.1, 0.1]],
  [0.3, [0.99, 0.55, 0.15]],
  [0.6, [0.98, 0.9, 0.35]],
  [0.8, [0.55, 0.82, 0.45]],
  [1.0, [0.2, 0.6, 0.75]],
];

/** RGB in [0, 1] for a scaled Jacobian; inverted quads (not above 0, or NaN) are COLOURS.inverted, magenta. */
export function jacobianRgb(j: number): [number, number, number] {
  if (!(j > 0)) return INVERTED_RGB;
  const t = Math.min(1, j);
  for (let i = 1; i < JACOBIAN_STOPS.length; ++i) {
    const [t1, c1] = JACOBIAN_STOPS[i]!;
    if (t <= t1) {
      const [t0, c0] = JACOBIAN_STOPS[i - 1]!;
      const s = (t - t0) / (t1 - t0);
      return [c0[0] + s * (c1[0] - c0[0]), c0[1] + s * (c1[1] - c0[1]), c0[2] + s * (c1[2] - c0[2])];
    }
  }
  return JACOBIAN_STOPS[JACOBIAN_STOPS.length - 1]![1];
}

export function rgbCss([r, g, b]: [number, number, number]): string {
  const h = (v: number): string =>
    Math.round(Math.max(0, Math.min(1, v)) * 255)
      .toString(16)
      .padStart(2, '0');
  return `#${h(r)}${h(g)}${h(b)}`;
}

/** A CSS linear-gradient of the Jacobian map, for the legend. */
export function jacobianGradientCss(): string {
  return `linear-gradient(to right, ${JACOBIAN_STOPS.map(([t, c]) => `${rgbCss(c)} ${t * 100}%`).join(', ')})`;
}

/** A scaled Jacobian's colour as CSS hex (the SVG writers' quad fill). */
export function jacobianCss(j: number): string {
  return rgbCss(jacobianRgb(j));
}
