// The paper's plots, live, with uPlot: distance to the target per robot (with D_val), det
// Sigma_merged on a log scale, the inner product P~.V~ and the facing error. Every chart shows
// the same time range so they read as one figure with the mode timeline below them.
import uPlot from "uplot";
import { robotColor, COLORS } from "./palette.js";

const VALUES_MS = 250; // the latest values in the chart heads are rewritten this often
const PLOT_HZ = 60; // the plots redraw at most about this often (every frame up to 60 frames/s)

const AXIS = { stroke: COLORS.plotAxis, grid: { stroke: COLORS.plotGrid, width: 1 }, ticks: { stroke: COLORS.plotGrid, width: 1 }, font: "11px system-ui, sans-serif", size: 40 };

const CHARTS = [
  { key: "distance", title: "distance to target", unit: "m", robots: true },
  { key: "merged", title: "det Σ merged", unit: "m⁴, log", robots: false },
  { key: "inner", title: "inner product P̃·Ṽ", unit: "", robots: true, range: [-1.05, 1.05] },
  { key: "facing", title: "facing error", unit: "deg", robots: true },
];

/** Every k-th element of `a`, and its last one. */
function strided(a, k) {
  const out = [];
  for (let i = 0; i < a.length; i += k) out.push(a[i]);
  if ((a.length - 1) % k !== 0) out.push(a[a.length - 1]);
  return out;
}

/** The decades of a log axis, every k-th so that labels keep `space` px apart. */
function decadeSplits(u, axisIdx, min, max) {
  const lo = Math.round(Math.log10(min));
  const hi = Math.round(Math.log10(max));
  const px = u.bbox.height / (window.devicePixelRatio || 1);
  const k = Math.max(1, Math.ceil((hi - lo) / Math.max(1, Math.floor(px / 16))));
  const out = [];
  for (let e = hi; e >= lo; e -= k) out.unshift(10 ** e);
  return out;
}

/** A log scale's range widened to whole decades (uPlot's own pads to very little). */
function decades(u, min, max) {
  if (!(min > 0) || !(max > 0)) return [1e-6, 1];
  const lo = Math.floor(Math.log10(min));
  const hi = Math.max(Math.ceil(Math.log10(max)), lo + 1);
  return [10 ** lo, 10 ** hi];
}

function fmt(v, digits = 3) {
  if (v == null || !isFinite(v)) return "–";
  const a = Math.abs(v);
  if (a !== 0 && (a < 1e-3 || a >= 1e5)) return v.toExponential(digits - 1).replace(/\.?0+e/, "e");
  return Number(v.toPrecision(digits)).toString();
}

export class Plots {
  constructor(host, formation) {
    this.host = host;
    this.f = formation;
    this.charts = new Map(); // key -> {u, box, value}
    this.ids = "";
    this.dVal = null;
    this.version = -1;
    this.draws = 0;
    this.range = [0, 1];
    this.drawnAt = -Infinity;
    this.valuesAt = -Infinity;
    this.width = 600; // of the charts, kept from the last resize (reading it per frame would lay out) [px]
    this.valuesVersion = -1; // the series version whose latest values are shown
    this.mergedDrawn = -1; // the det series' length when last drawn
    new ResizeObserver(() => this.#resize()).observe(host);
  }

  /** D_val of the NMPFCs, drawn as the distance plot's reference line [m]. */
  setReference(dVal) {
    if (dVal === this.dVal) return;
    this.dVal = dVal;
    this.ids = ""; // rebuild with the reference series
  }

  /** The number of samples in the distance series (what the tests watch grow). */
  points() {
    return this.f.x.length;
  }

  /**
   * Redraws when the series changed, at most about PLOT_HZ times a second (the frame's time
   * `now` and the frame interval `dt` [ms]); returns whether it did.
   */
  update(now = performance.now(), dt = 16.7) {
    const key = this.f.ids.join(",") + `|${this.dVal}`;
    if (key !== this.ids) this.#build(key);
    const drew = this.#draw(now, dt);
    this.#values(now);
    return drew;
  }

  /** Redraws the charts if the series changed and the last redraw is old enough. */
  #draw(now, dt) {
    if (this.f.version === this.version) return false;
    // Every frame with new samples at up to 60 frames/s; every other at 120.
    if (now - this.drawnAt < 1000 / PLOT_HZ - 0.75 * dt) return false;
    this.drawnAt = now;
    this.version = this.f.version;
    const x = this.f.x;
    const m = this.f.mergedSeries();
    const t0 = Math.min(x.length ? x[0] : Infinity, m?.x.length ? m.x[0] : Infinity);
    const t1 = Math.max(x.length ? x[x.length - 1] : -Infinity, m?.x.length ? m.x[m.x.length - 1] : -Infinity);
    this.range = isFinite(t0) && isFinite(t1) ? [Math.min(t0, 0), Math.max(t1, t0 + 1)] : [0, 1];
    const ids = this.f.ids;
    // At most about two samples per pixel column are drawn; the values shown are the latest.
    const k = Math.max(1, Math.ceil(x.length / (2 * Math.max(this.width, 100))));
    const view = (a) => (k === 1 ? a : strided(a, k));
    const xs = view(x);
    const series = (m) => ids.map((id) => view(m.get(id)));
    const latest = (m) => ids.map((id) => m.get(id));
    this.#set("distance", [xs, ...series(this.f.distance), ...(this.dVal ? [xs.map(() => this.dVal)] : [])], latest(this.f.distance));
    this.#set("inner", [xs, ...series(this.f.inner)], latest(this.f.inner));
    this.#set("facing", [xs, ...series(this.f.facing)], latest(this.f.facing));
    const mc = this.charts.get("merged");
    const mLen = m ? m.x.length : 0;
    if (mc && (mLen !== this.mergedDrawn || mc.u.scales.x.max !== this.range[1])) {
      this.mergedDrawn = mLen;
      this.#set("merged", m ? [m.x, m.det] : [[], []], m ? [m.det] : []);
      mc.label.textContent = m ? `robot ${m.id}'s estimator` : "nothing merged yet";
    }
    this.draws++;
    return true;
  }

  /** The x pixel range of the plotting area (CSS pixels, relative to the host) and the time range. */
  frame() {
    const c = this.charts.get("distance");
    if (!c) return null;
    const dpr = window.devicePixelRatio || 1;
    return { left: c.u.bbox.left / dpr, width: c.u.bbox.width / dpr, t0: this.range[0], t1: this.range[1] };
  }

  #set(key, data, valueSeries) {
    const c = this.charts.get(key);
    if (!c) return;
    c.u.batch(() => {
      c.u.setData(data, false);
      c.u.setScale("x", { min: this.range[0], max: this.range[1] });
    });
    c.latest = valueSeries;
  }

  /** The latest values in the chart heads, of what was drawn: text, so a few times a second. */
  #values(now) {
    if (this.valuesVersion === this.version || now - this.valuesAt < VALUES_MS) return;
    this.valuesVersion = this.version;
    this.valuesAt = now;
    for (const c of this.charts.values()) {
      c.values.forEach((span, i) => {
        const s = c.latest?.[i];
        const text = s && s.length ? fmt(s[s.length - 1]) : "–";
        if (span.textContent !== text) span.textContent = text;
      });
    }
  }

  #build(ids) {
    this.ids = ids;
    for (const c of this.charts.values()) {
      c.u.destroy();
      c.box.remove();
    }
    this.charts.clear();
    for (const spec of CHARTS) this.#chart(spec);
    this.version = -1;
    this.valuesVersion = -1;
    this.mergedDrawn = -1;
    this.#resize();
  }

  #chart(spec) {
    const box = document.createElement("div");
    box.className = "plot";
    box.dataset.plot = spec.key;
    const head = document.createElement("div");
    head.className = "plot-head";
    const title = document.createElement("span");
    title.className = "plot-title";
    title.textContent = spec.title;
    const unit = document.createElement("span");
    unit.className = "plot-unit";
    unit.textContent = spec.unit ? ` [${spec.unit}]` : "";
    const label = document.createElement("span");
    label.className = "plot-note";
    head.append(title, unit, label);
    const values = [];
    const legend = document.createElement("span");
    legend.className = "plot-values";
    const ids = spec.robots ? this.f.ids : [null];
    for (const id of ids) {
      const v = document.createElement("span");
      v.className = "plot-value";
      v.style.color = id == null ? COLORS.merged : robotColor(id);
      v.title = id == null ? "latest" : `robot ${id}, latest`;
      const s = document.createElement("b");
      v.append(id == null ? "" : `R${id} `, s);
      legend.append(v);
      values.push(s);
    }
    head.append(legend);
    const area = document.createElement("div");
    area.className = "plot-area";
    box.append(head, area);
    this.host.append(box);
    const series = [{ label: "t [s]" }];
    if (spec.robots) {
      for (const id of this.f.ids) series.push({ label: `robot ${id}`, stroke: robotColor(id), width: 1.5, spanGaps: false, points: { show: false } });
      if (spec.key === "distance" && this.dVal) series.push({ label: "D_val", stroke: COLORS.plotRef, width: 1, dash: [5, 4], points: { show: false } });
    } else series.push({ label: "det", stroke: COLORS.merged, width: 1.5, points: { show: false } });
    const y = spec.key === "merged" ? { distr: 3, log: 10, range: decades } : spec.range ? { range: spec.range } : spec.key === "distance" ? { range: (u, min, max) => [0, Math.max(max, 0.5) * 1.08] } : { auto: true };
    const last = spec === CHARTS[CHARTS.length - 1];
    const opts = {
      width: 300,
      height: 100,
      legend: { show: false },
      cursor: { sync: { key: "cohort-plots" }, points: { show: false }, drag: { x: false, y: false } },
      scales: { x: { time: false, auto: false }, y },
      axes: [
        // One time axis for the figure: the bottom chart's, labelled; the others keep its grid.
        last ? { ...AXIS, size: 30, space: 50, label: "t [s]", labelSize: 12, labelFont: AXIS.font, values: (u, splits) => splits.map((v) => fmt(v)) } : { ...AXIS, size: 4, space: 50, values: (u, splits) => splits.map(() => "") },
        spec.key === "merged"
          ? { ...AXIS, size: 50, splits: decadeSplits, filter: (u, splits) => splits, values: (u, splits) => splits.map((v) => fmt(v, 1)) }
          : { ...AXIS, size: 50, space: 18, values: (u, splits) => splits.map((v) => fmt(v, 2)) },
      ],
      series,
    };
    const u = new uPlot(opts, [[], ...series.slice(1).map(() => [])], area);
    this.charts.set(spec.key, { u, box, area, values, label });
  }

  #resize() {
    if (!this.charts.size) return;
    const heads = 20;
    const axis = 30 - 4; // the bottom chart's time axis
    const h = Math.max(24, Math.floor((this.host.clientHeight - axis) / this.charts.size) - heads - 2);
    const w = Math.max(100, this.host.clientWidth - 12);
    this.width = w;
    let i = 0;
    for (const c of this.charts.values()) c.u.setSize({ width: w, height: h + (++i === this.charts.size ? axis : 0) });
    this.version = -1;
  }
}
