// Small 2D-canvas charts of the side panel: the energy J against the normalisation
// iteration (paper section 2.4), and quality histograms (as in the paper's Fig. 9).

function prepare(canvas: HTMLCanvasElement): { g: CanvasRenderingContext2D; w: number; h: number } {
  const ratio = window.devicePixelRatio || 1;
  const w = canvas.clientWidth || canvas.width,
    h = canvas.clientHeight || canvas.height;
  canvas.width = Math.round(w * ratio);
  canvas.height = Math.round(h * ratio);
  const g = canvas.getContext('2d')!;
  g.setTransform(ratio, 0, 0, ratio, 0, 0);
  g.clearRect(0, 0, w, h);
  g.font = '10px system-ui, sans-serif';
  return { g, w, h };
}

function niceNumber(v: number): string {
  if (v === 0) return '0';
  const a = Math.abs(v);
  return a >= 1e4 || a < 1e-2 ? v.toExponential(1) : Number(v.toPrecision(3)).toString();
}

export interface EnergyPlot {
  /** J after the first normalisation (index 0), then after each iteration. */
  history: Float64Array;
  /** J of the linear field (before normalisation), drawn dashed. */
  linear?: number;
  /** The iteration shown in the step-through mode. */
  marker?: number;
}

export function drawEnergyPlot(canvas: HTMLCanvasElement, plot: EnergyPlot | undefined): void {
  const { g, w, h } = prepare(canvas);
  const left = 44,
    right = 8,
    top = 8,
    bottom = 20;
  g.strokeStyle = '#bbb';
  g.strokeRect(left, top, w - left - right, h - top - bottom);
  if (!plot || plot.history.length === 0) {
    g.fillStyle = '#888';
    g.fillText('no normalisation iterations yet', left + 6, top + 16);
    return;
  }
  const values = [...plot.history, ...(plot.linear !== undefined ? [plot.linear] : [])].filter(Number.isFinite);
  let lo = Math.min(...values),
    hi = Math.max(...values);
  if (hi - lo < 1e-12 * Math.max(1, Math.abs(hi))) {
    lo -= 0.5 * Math.max(1e-9, Math.abs(lo) * 0.01);
    hi += 0.5 * Math.max(1e-9, Math.abs(hi) * 0.01);
  }
  const last = Math.max(1, plot.history.length - 1);
  const X = (i: number): number => left + ((w - left - right) * i) / last;
  const Y = (v: number): number => top + (h - top - bottom) * (1 - (v - lo) / (hi - lo));
  g.fillStyle = '#555';
  g.textAlign = 'right';
  g.fillText(niceNumber(hi), left - 4, top + 8);
  g.fillText(niceNumber(lo), left - 4, h - bottom);
  g.textAlign = 'center';
  g.fillText('0', X(0), h - 6);
  g.fillText(String(last), X(last), h - 6);
  g.fillText('iteration', (left + w - right) / 2, h - 6);
  if (plot.linear !== undefined && Number.isFinite(plot.linear)) {
    g.setLineDash([4, 3]);
    g.strokeStyle = '#999';
    g.beginPath();
    g.moveTo(left, Y(plot.linear));
    g.lineTo(w - right, Y(plot.linear));
    g.stroke();
    g.setLineDash([]);
  }
  g.strokeStyle = '#1b7f79';
  g.lineWidth = 1.5;
  g.beginPath();
  plot.history.forEach((v, i) => (i === 0 ? g.moveTo(X(i), Y(v)) : g.lineTo(X(i), Y(v))));
  g.stroke();
  g.fillStyle = '#1b7f79';
  if (plot.history.length <= 60) plot.history.forEach((v, i) => g.fillRect(X(i) - 1.5, Y(v) - 1.5, 3, 3));
  if (plot.marker !== undefined) {
    const i = Math.min(plot.marker, plot.history.length - 1);
    g.strokeStyle = '#d62728';
    g.lineWidth = 1;
    g.beginPath();
    g.moveTo(X(i), top);
    g.lineTo(X(i), h - bottom);
    g.stroke();
    g.beginPath();
    g.arc(X(i), Y(plot.history[i]!), 3.5, 0, 2 * Math.PI);
    g.fillStyle = '#d62728';
    g.fill();
  }
}

export interface Histogram {
  values: Float64Array;
  min: number;
  max: number;
  bins: number;
  label: string;
  colour: (x: number) => string;
}

/** Counts per bin (fractions of the total) drawn as bars, with the minimum marked. */
export function drawHistogram(canvas: HTMLCanvasElement, hist: Histogram | undefined): void {
  const { g, w, h } = prepare(canvas);
  const left = 30,
    right = 8,
    top = 14,
    bottom = 20;
  g.strokeStyle = '#bbb';
  g.strokeRect(left, top, w - left - right, h - top - bottom);
  if (!hist || hist.values.length === 0) {
    g.fillStyle = '#888';
    g.fillText('nothing to show yet', left + 6, top + 16);
    return;
  }
  const counts = new Array<number>(hist.bins).fill(0);
  let smallest = Infinity;
  for (const v of hist.values) {
    smallest = Math.min(smallest, v);
    const b = Math.floor(((v - hist.min) / (hist.max - hist.min)) * hist.bins);
    counts[Math.max(0, Math.min(hist.bins - 1, b))]!++;
  }
  const peak = Math.max(...counts) / hist.values.length;
  const bw = (w - left - right) / hist.bins;
  counts.forEach((c, b) => {
    const f = c / hist.values.length;
    const bh = ((h - top - bottom) * f) / Math.max(1e-12, peak);
    g.fillStyle = hist.colour(hist.min + ((b + 0.5) * (hist.max - hist.min)) / hist.bins);
    g.fillRect(left + b * bw + 0.5, h - bottom - bh, Math.max(1, bw - 1), bh);
  });
  g.fillStyle = '#555';
  g.textAlign = 'left';
  g.fillText(`${hist.label} (n = ${hist.values.length}, min ${niceNumber(smallest)})`, left, 10);
  g.textAlign = 'right';
  g.fillText(`${(100 * peak).toFixed(0)}%`, left - 3, top + 8);
  g.textAlign = 'center';
  g.fillText(niceNumber(hist.min), left, h - 6);
  g.fillText(niceNumber(hist.max), w - right, h - 6);
}
