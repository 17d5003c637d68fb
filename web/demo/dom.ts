// The demo page's elements, looked up once by id (web/demo/index.html).
export const $ = <T extends HTMLElement>(selector: string): T => document.querySelector<T>(selector)!;

export const elements = {
  view: $<HTMLDivElement>('#view'),
  select: $<HTMLSelectElement>('#example'),
  status: $<HTMLParagraphElement>('#status'),
  warnings: $<HTMLDivElement>('#warnings'),
  report: $<HTMLPreElement>('#report'),
  figures: $<HTMLTableElement>('#figures'),
  legend: $<HTMLDivElement>('#legend'),
  hud: $<HTMLDivElement>('#hud'),
  layers: $<HTMLDivElement>('#layers'),
  loops: $<HTMLDivElement>('#loops'),
  energyPlot: $<HTMLCanvasElement>('#energy-plot'),
  angleHistogram: $<HTMLCanvasElement>('#hist-angle'),
  jacobianHistogram: $<HTMLCanvasElement>('#hist-jacobian'),
  stepSlider: $<HTMLInputElement>('#step-slider'),
  stepLabel: $<HTMLDivElement>('#step-label'),
};

/** A number field's value (undefined when empty; NaN passed on for the library to name). */
export function numberInput(id: string): number | undefined {
  const raw = $<HTMLInputElement>(id).value.trim();
  if (raw === '') return undefined;
  return Number(raw);
}

export function escapeHtml(s: string): string {
  return s.replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);
}

/** A figure for the panels: integers as they are, others to `digits` significant digits. */
export function fmt(v: number | undefined, digits = 3): string {
  if (v === undefined || !Number.isFinite(v)) return '–';
  if (Number.isInteger(v)) return String(v);
  const a = Math.abs(v);
  return a !== 0 && (a < 1e-3 || a >= 1e5) ? v.toExponential(2) : Number(v.toPrecision(digits)).toString();
}
