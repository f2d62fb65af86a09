// The coverage chart (Chart.js): C(t) in %, the target line, T95 and the
// slider's cursor, against trial time (s).

export class CoverageChart {
  // The Chart.js instance is kept in charts.coverage (the browser test reads it).
  constructor(canvas, state, charts) {
    this.canvas = canvas;
    this.state = state;
    this.charts = charts;
  }

  draw(t) {
    if (!window.Chart) return;
    const state = this.state;
    const cov = state.coverage;
    const pts = cov.t.map((x, i) => ({ x, y: 100 * cov.c[i] }));
    const tMax = Math.max(state.tEnd, 1);
    const target = 100 * cov.target;
    const t95 = cov.t95 === null ? [] : [{ x: cov.t95, y: 0 }, { x: cov.t95, y: 100 }];
    const cursor = [{ x: t, y: 0 }, { x: t, y: 100 }];
    const chart = this.charts.coverage;
    if (!chart) {
      this.charts.coverage = this.create(pts, tMax, target, t95, cursor);
      return;
    }
    const ds = chart.data.datasets;
    ds[0].data = pts;
    ds[1].data = [{ x: 0, y: target }, { x: tMax, y: target }];
    ds[2].data = t95;
    ds[2].label = cov.t95 === null ? "T95 (not reached)" : `T95 = ${cov.t95.toFixed(1)} s`;
    ds[3].data = cursor;
    chart.options.scales.x.max = tMax;
    chart.update("none");
  }

  create(pts, tMax, target, t95, cursor) {
    return new window.Chart(this.canvas, {
      type: "line",
      data: {
        datasets: [
          { label: "coverage C(t) %", data: pts, borderColor: "#2563eb", backgroundColor: "rgba(37,99,235,.12)", fill: true, pointRadius: 0, borderWidth: 2 },
          { label: `${target.toFixed(0)} % line`, data: [{ x: 0, y: target }, { x: tMax, y: target }], borderColor: "#dc2626", borderDash: [6, 4], pointRadius: 0, borderWidth: 1.5 },
          { label: "T95", data: t95, borderColor: "#16a34a", pointRadius: 0, borderWidth: 2 },
          { label: "slider", data: cursor, borderColor: "rgba(17,24,39,.45)", pointRadius: 0, borderWidth: 1 },
        ],
      },
      options: {
        animation: false, parsing: false, normalized: true, responsive: true, maintainAspectRatio: false,
        interaction: { mode: "nearest", axis: "x", intersect: false },
        scales: {
          x: { type: "linear", min: 0, max: tMax, title: { display: true, text: "trial time (s)" } },
          y: { min: 0, max: 100, title: { display: true, text: "coverage (%)" } },
        },
        plugins: { legend: { labels: { boxWidth: 14, filter: (item) => item.datasetIndex !== 3 } }, decimation: { enabled: false } },
      },
    });
  }
}
