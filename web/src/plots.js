// Small uPlot helpers shared by the pages: plots as wide as their card (they follow it when
// the window changes), and value axes labelled with as many decimals as their ticks need.
import uPlot from 'uplot';

const COLORS = ['#1d4ed8', '#dc2626', '#15803d', '#9333ea', '#ea580c'];

/** Tick labels that tell the ticks apart and say their values: the fewest decimals at which
 * no two ticks read the same (0.0495 and 0.0505 are not both "0.05") and none is rounded by
 * more than a thousandth of the tick spacing (0.05 is not "0.1"); exponents for very large or
 * very small values. */
export function tickLabels(splits) {
  const finite = splits.filter((v) => v != null && Number.isFinite(v));
  let step = Infinity;
  for (let k = 1; k < finite.length; k++) step = Math.min(step, Math.abs(finite[k] - finite[k - 1]));
  if (!Number.isFinite(step) || step === 0) step = Math.max(1e-12, Math.abs(finite[0] || 1));
  const fits = (labels) => new Set(labels).size === labels.length &&
    splits.every((v, k) => v == null || Math.abs(Number(labels[k]) - v) <= step * 1e-3);
  const big = Math.max(0, ...finite.map(Math.abs));
  if (big !== 0 && (big >= 1e6 || big < 1e-4)) {
    for (let d = 0; d <= 8; d++) {
      const s = splits.map((v) => (v == null ? '' : v.toExponential(d)));
      if (fits(s)) return s;
    }
  }
  for (let d = 0; d <= 10; d++) {
    const s = splits.map((v) => (v == null ? '' : v.toFixed(d)));
    if (fits(s)) return s.map((x) => (/^-0(\.0*)?$/.test(x) ? x.slice(1) : x));
  }
  return splits.map((v) => String(v));
}

const valueAxis = (label) => ({
  label,
  space: 24,  // px between ticks at least: three or more on a card's plot
  values: (u, splits) => tickLabels(splits),
  // Room for the longest label (about 7 px a character at 12 px) and the axis title.
  size: (u, values) => Math.max(50, 20 + 7 * Math.max(0, ...(values || []).map((v) => String(v).length))),
});

/** Keeps `plot` as wide as `el` (its card's content box), now and when the layout changes. */
function fitWidth(plot, el, height) {
  const width = () => Math.max(200, Math.floor(el.clientWidth || el.parentElement.clientWidth));
  plot.setSize({ width: width(), height });
  const ro = new ResizeObserver(() => {
    const w = width();
    if (Math.abs(w - plot.width) > 1) plot.setSize({ width: w, height });
  });
  ro.observe(el);
  // The browser test checks every live plot's width against its card and its tick labels.
  (window.__plots ||= new Set()).add(plot);
  const destroy = plot.destroy.bind(plot);
  plot.destroy = () => { ro.disconnect(); window.__plots.delete(plot); destroy(); };
  return plot;
}

/** A time plot: x = t [s], one line per label. */
export function timePlot(el, title, yLabel, labels, width = 440, height = 220) {
  const series = [{ label: 't [s]' }, ...labels.map((l, i) => ({ label: l, stroke: COLORS[i], width: 1.5 }))];
  return fitWidth(new uPlot({
    title, width, height, series,
    scales: { x: { time: false } },
    axes: [{ label: 't [s]' }, valueAxis(yLabel)],
    legend: { live: false },
  }, [[], ...labels.map(() => [])], el), el, height);
}

/** An x-y plot with lines (and optional point-only series). */
export function xyPlot(el, title, xLabel, yLabel, series, width = 440, height = 260, extra = {}) {
  return fitWidth(new uPlot({
    title, width, height,
    series: [{ label: xLabel }, ...series],
    scales: { x: { time: false } },
    axes: [{ label: xLabel, values: (u, splits) => tickLabels(splits) }, valueAxis(yLabel)],
    legend: { live: false },
    ...extra,
  }, [[], ...series.map(() => [])], el), el, height);
}

export const pointsOnly = (color, size = 5) => ({
  stroke: color, fill: color, width: 0, paths: () => null, points: { show: true, size, fill: color, stroke: color },
});
export { COLORS };
