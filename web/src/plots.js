// Small uPlot helpers shared by the pages.
import uPlot from 'uplot';

const COLORS = ['#1d4ed8', '#dc2626', '#15803d', '#9333ea', '#ea580c'];

/** A time plot: x = t [s], one line per label. */
export function timePlot(el, title, yLabel, labels, width = 440, height = 200) {
  const series = [{ label: 't [s]' }, ...labels.map((l, i) => ({ label: l, stroke: COLORS[i], width: 1.5 }))];
  return new uPlot({
    title, width, height, series,
    scales: { x: { time: false } },
    axes: [{ label: 't [s]' }, { label: yLabel }],
    legend: { live: false },
  }, [[], ...labels.map(() => [])], el);
}

/** An x-y plot with lines (and optional point-only series). */
export function xyPlot(el, title, xLabel, yLabel, series, width = 440, height = 260, extra = {}) {
  return new uPlot({
    title, width, height,
    series: [{ label: xLabel }, ...series],
    scales: { x: { time: false } },
    axes: [{ label: xLabel }, { label: yLabel }],
    legend: { live: false },
    ...extra,
  }, [[], ...series.map(() => [])], el);
}

export const pointsOnly = (color, size = 5) => ({
  stroke: color, fill: color, width: 0, paths: () => null, points: { show: true, size, fill: color, stroke: color },
});
export { COLORS };
