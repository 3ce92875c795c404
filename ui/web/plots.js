// Live plots with uPlot (vendor/uPlot.iife.min.js, the global `uPlot`):
// speed, gamma with mu_gamma, and psi_push over time (stacked, one shared
// cursor, like the paper's Fig. 9), and psi_push over alpha (Fig. 7).

const AXIS = { stroke: '#8b949e', grid: { stroke: 'rgba(255,255,255,0.06)' }, ticks: { stroke: 'rgba(255,255,255,0.1)' }, font: '11px system-ui, sans-serif' };
const SYNC = uPlot.sync('cp-signals');
const WINDOW_S = 60;  // the time plots follow the last minute; zoom by dragging

const CHART_H = 88;

function timeChart(el, label, series, yRange, owner, ySplits) {
  const opts = {
    width: el.clientWidth || 600,
    height: CHART_H,
    // A drag zooms (and stops following the newest data); a double-click follows again.
    hooks: { setSelect: [u => { if (u.select.width > 0) owner.follow = false; }] },
    legend: { live: true },
    cursor: { sync: { key: SYNC.key }, drag: { x: true, y: false } },
    scales: { x: { time: false }, y: yRange ? { range: yRange } : { auto: true } },
    axes: [
      { ...AXIS, size: 28, values: (u, v) => v.map(s => s + ' s') },
      { ...AXIS, size: 52, space: 16, label, labelSize: 14, labelFont: '11px system-ui, sans-serif',
        ...(ySplits ? { splits: ySplits, values: (u, v) => v.map(x => +x.toFixed(2)) } : {}) },
    ],
    series: [{ label: 't', value: (u, v) => v == null ? '–' : v.toFixed(2) + ' s' }, ...series.map(s => ({ width: 1.6, points: { show: false }, spanGaps: false, ...s }))],
  };
  const chart = new uPlot(opts, [[], ...series.map(() => [])], el);
  new ResizeObserver(() => chart.setSize({ width: el.clientWidth, height: CHART_H })).observe(el);
  el.addEventListener('dblclick', () => { owner.follow = true; owner.refollow(); });
  return chart;
}

export class Plots {
  constructor() {
    this.follow = true;
    this.cols = null;
    this.speed = timeChart(document.getElementById('plot-speed'), 'm/s',
      [{ label: 'speed', stroke: '#ffa657', value: (u, v) => v == null ? '–' : v.toFixed(3) }],
      (u, min, max) => [0, Math.max(0.05, (max || 0) * 1.15)], this);
    this.gamma = timeChart(document.getElementById('plot-gamma'), 'rad',
      [{ label: 'γ', stroke: '#58a6ff', value: (u, v) => v == null ? '–' : v.toFixed(3) },
       { label: 'μγ', stroke: '#3fb950', dash: [5, 4], value: (u, v) => v == null ? '–' : v.toFixed(3) }],
      // Symmetric about 0: the sign of gamma is the side the object drifts to.
      (u, min, max) => { const m = 1.15 * Math.max(0.1, Math.abs(min || 0), Math.abs(max || 0)); return [-m, m]; }, this,
      (u, axis, min, max) => [min / 1.15, 0, max / 1.15]);
    this.psi = timeChart(document.getElementById('plot-psi'), 'ψ push',
      [{ label: 'ψ push', stroke: '#bc8cff', fill: 'rgba(188,140,255,0.12)', value: (u, v) => v == null ? '–' : v.toFixed(2) }],
      [0, 1.05], this);
    const el = document.getElementById('plot-activation');
    this.activation = new uPlot({
      width: el.clientWidth || 400,
      height: Math.max(160, el.clientHeight - 30),
      legend: { live: false },
      cursor: { drag: { x: false, y: false } },
      scales: { x: { time: false, range: [0, 2 * Math.PI] }, y: { range: [0, 1.05] } },
      axes: [
        { ...AXIS, size: 30, label: 'α (rad, 0..2π)', labelSize: 14, labelFont: '11px system-ui, sans-serif',
          splits: () => [0, Math.PI / 2, Math.PI, 1.5 * Math.PI, 2 * Math.PI],
          values: (u, v) => v.map(x => ['0', 'π/2', 'π', '3π/2', '2π'][Math.round(x / (Math.PI / 2))] ?? '') },
        { ...AXIS, size: 40, label: 'ψ push', labelSize: 14, labelFont: '11px system-ui, sans-serif' },
      ],
      series: [
        { label: 'α' },
        { label: 'samples', stroke: '#bc8cff', width: 0, paths: () => null, points: { show: true, size: 5, width: 1, fill: 'rgba(188,140,255,0.8)', stroke: '#bc8cff' } },
        { label: 'N(μα, σα) now', stroke: '#3fb950', width: 2, spanGaps: true, points: { show: false } },
      ],
    }, [[], [], []], el);
    new ResizeObserver(() => this.activation.setSize({ width: el.clientWidth, height: Math.max(160, el.clientHeight - 30) })).observe(el);
  }

  // cols: the client's history columns (arrays of equal length). The time
  // plots run on the push's clock (push_t, summary.json's time_s): the ticks
  // while the session waited (holding, robot or object not seen) have none
  // and are left out, so the plots start where the push starts.
  update(cols) {
    const keep = [];
    for (let i = 0; i < cols.push_t.length; ++i) if (Number.isFinite(cols.push_t[i])) keep.push(i);
    if (!keep.length) return;
    const nil = v => (v == null || !Number.isFinite(v) ? null : v);
    const pick = c => keep.map(i => nil(c[i]));
    const t = keep.map(i => cols.push_t[i]);
    this.speed.setData([t, pick(cols.speed)], false);
    this.gamma.setData([t, pick(cols.gamma), pick(cols.mu_gamma)], false);
    this.psi.setData([t, pick(cols.psi_push)], false);
    this.cols = { ...cols, t };
    if (this.follow) this.refollow();
    this.updateActivation(cols);
  }

  // The time plots show the last WINDOW_S seconds.
  refollow() {
    const t = this.cols && this.cols.t;
    if (!t || !t.length) return;
    const t1 = t[t.length - 1];
    const t0 = Math.max(t[0], t1 - WINDOW_S);
    for (const c of [this.speed, this.gamma, this.psi]) c.setScale('x', { min: t0, max: Math.max(t1, t0 + 1) });
  }

  updateActivation(cols) {
    // The last 1500 samples where the skill computed alpha, alpha wrapped to
    // [0, 2pi) so that the push direction (alpha near pi) sits in the middle.
    const wrap = a => ((a % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI);
    const samples = [];
    const n = cols.t.length;
    for (let i = Math.max(0, n - 1500); i < n; ++i) {
      const a = cols.alpha[i], p = cols.psi_push[i];
      if (Number.isFinite(a) && Number.isFinite(p)) samples.push([wrap(a), p]);
    }
    let mu = null, sigma = null;
    for (let i = n - 1; i >= 0; --i) {
      if (Number.isFinite(cols.mu_alpha[i]) && Number.isFinite(cols.sigma_alpha[i])) { mu = cols.mu_alpha[i]; sigma = cols.sigma_alpha[i]; break; }
    }
    const curve = [];
    if (mu !== null && sigma > 0) {
      for (let k = 0; k <= 240; ++k) {
        const a = (2 * Math.PI * k) / 240;
        let d = a - wrap(mu);
        d = Math.atan2(Math.sin(d), Math.cos(d));
        curve.push([a, Math.exp(-(d * d) / (2 * sigma * sigma))]);
      }
    }
    // One x axis for both series: merge, sorted, null where a series has no point.
    const rows = samples.map(s => [s[0], s[1], null]).concat(curve.map(c => [c[0], null, c[1]]));
    rows.sort((a, b) => a[0] - b[0]);
    this.activation.setData([rows.map(r => r[0]), rows.map(r => r[1]), rows.map(r => r[2])]);
  }
}
