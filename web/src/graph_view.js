// Draws the laid-out graph as SVG: process groups, components with their ports (inputs on top,
// outputs below, each output labelled with its topic's rate where its edges leave), external
// topics, and the edges (each with its topic, consumer and rate as a tooltip and data-rate). Names are SVG text and data attributes
// (data-component, data-topic, data-from/data-to) so that find-in-page, screen readers and tests
// see them. Pan with the mouse, zoom with the wheel, double-click to fit; a click selects.
import { layout, subtitle, SIZES, nodeId, externalId, outPortId, inPortId } from "./graph_layout.js";
import { structureKey } from "./graph_model.js";

const SVG = "http://www.w3.org/2000/svg";

function el(name, attrs = {}, parent = null) {
  const e = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

function text(parent, x, y, s, cls, anchor = "start") {
  const t = el("text", { x, y, class: cls, "text-anchor": anchor }, parent);
  t.textContent = s;
  return t;
}

/** "100 Hz", "7.9 Hz", "0.50 Hz", "–" for a topic that has not published. */
export function rateText(info) {
  if (!info || info.count === 0 || info.last_ns < 0) return "no data";
  const r = info.rate_hz;
  if (r >= 99.5) return `${Math.round(r)} Hz`;
  if (r >= 9.95) return `${r.toFixed(1)} Hz`;
  if (r > 0) return `${r.toFixed(2)} Hz`;
  return "0 Hz";
}

export class GraphView {
  /** host: the element to draw in; onSelect(name) is called when a component is clicked. */
  constructor(host, onSelect) {
    this.host = host;
    this.onSelect = onSelect;
    this.svg = el("svg", { class: "graph", role: "img", "aria-label": "component graph" }, host);
    this.root = el("g", {}, this.svg);
    this.key = null;
    this.model = null;
    this.box = null;
    this.view = { x: 0, y: 0, k: 1 };
    this.selected = null;
    this.edges = []; // {g, label, from}
    this.ports = new Map(); // topic -> {g, rate}: an output port and its rate text
    this.nodes = new Map(); // name -> node <g>
    this.pending = null;
    this.laidOut = 0;
    this.userMoved = false;
    this.#interaction();
    new ResizeObserver(() => {
      if (!this.userMoved) this.fit();
    }).observe(host);
  }

  /** Takes a new model; lays it out again only when its structure changed. */
  setModel(m) {
    this.model = m;
    const key = structureKey(m);
    if (key !== this.key) {
      this.key = key;
      this.#relayout(m, key);
    } else this.#refresh();
  }

  select(name) {
    this.selected = name;
    for (const [n, g] of this.nodes) g.classList.toggle("selected", n === name);
    this.#focus(name);
  }

  /** Brings out component `name`'s edges and neighbours (null: none); the rest fades. */
  #focus(name) {
    this.svg.classList.toggle("focus", name != null);
    const near = new Set([name]);
    const pub = this.model?.publisher;
    for (const e of this.edges) {
      const on = name != null && (e.toComponent === name || pub?.get(e.from) === name);
      e.g.classList.toggle("hl", on);
      if (on) near.add(e.toComponent).add(pub?.get(e.from) ?? e.from);
    }
    for (const [n, g] of this.nodes) g.classList.toggle("hl", name != null && near.has(n));
  }

  fit() {
    if (!this.box) return;
    const w = this.host.clientWidth || 1;
    const h = this.host.clientHeight || 1;
    const k = Math.min(w / (this.box.width + 20), h / (this.box.height + 20), 1.6);
    this.view = { k, x: (w - this.box.width * k) / 2, y: (h - this.box.height * k) / 2 };
    this.#applyView();
  }

  async #relayout(m, key) {
    let box;
    try {
      box = await layout(m);
    } catch (e) {
      console.error("cohort: graph layout failed", e);
      return;
    }
    if (key !== this.key) return; // a newer structure is being laid out
    this.box = box;
    this.#draw(m, box);
    this.laidOut++;
    if (!this.userMoved) this.fit();
    this.#refresh();
  }

  #draw(m, box) {
    this.root.replaceChildren();
    this.edges = [];
    this.ports.clear();
    this.nodes.clear();
    const groups = el("g", { class: "groups" }, this.root);
    const edgeLayer = el("g", { class: "edges" }, this.root);
    const nodeLayer = el("g", { class: "nodes" }, this.root);
    for (const g of box.groups) this.#drawGroup(groups, g, m);
    m.connections.forEach((e, i) => this.#drawEdge(edgeLayer, e, box.edges[i]));
    for (const t of m.externals) this.#drawExternal(nodeLayer, t, box.nodes.get(externalId(t)), box);
    for (const c of m.components) this.#drawComponent(nodeLayer, c, box.nodes.get(nodeId(c.name)), box);
    this.select(this.selected);
  }

  #drawGroup(parent, g, m) {
    const label = m.groups.length === 1 && g.process === "" ? "one process (no process tags)" : g.process === "" ? "untagged" : `process ${g.process}`;
    const gg = el("g", { class: "group", "data-process": g.process }, parent);
    el("rect", { x: g.x, y: g.y, width: g.w, height: g.h, rx: 8 }, gg);
    text(gg, g.x + 12, g.y + 19, label, "group-label");
  }

  #drawEdge(parent, e, b) {
    if (!b || b.points.length < 2) return;
    const to = e.toPort ? `${e.toComponent}.${e.toPort}` : e.toComponent;
    const g = el("g", { class: "edge", "data-from": e.from, "data-to": to, "data-to-component": e.toComponent }, parent);
    const d = b.points.map((p, i) => `${i ? "L" : "M"}${p.x.toFixed(1)},${p.y.toFixed(1)}`).join("");
    el("path", { d, class: "edge-hit" }, g);
    el("path", { d, class: "edge-line", "marker-end": "url(#arrow)" }, g);
    const title = el("title", {}, g);
    title.textContent = `${e.from} → ${to}`;
    this.edges.push({ g, title, from: e.from, to, toComponent: e.toComponent });
  }

  /** An output port: its square on the bottom edge, its name and its topic's rate above it. */
  #drawOutput(parent, topic, name, p, bottom) {
    if (!p) return;
    const g = el("g", { class: "port out", "data-port": topic, "data-topic": topic }, parent);
    el("rect", { x: p.x, y: p.y, width: p.w, height: p.h, rx: 1.5 }, g);
    const cx = p.x + p.w / 2;
    text(g, cx, bottom - 17, name, "port-label", "middle");
    const rate = text(g, cx, bottom - 6, "", "port-rate", "middle");
    this.ports.set(topic, { g, rate });
  }

  #drawComponent(parent, c, b, box) {
    if (!b) return;
    const g = el("g", { class: "node", "data-component": c.name, "data-type": c.type, tabindex: "0", role: "button" }, parent);
    g.setAttribute("aria-label", `component ${c.name}${c.type ? `, ${c.type}` : ""}`);
    el("rect", { x: b.x, y: b.y, width: b.w, height: b.h, rx: 6, class: "node-box" }, g);
    el("rect", { x: b.x + 0.5, y: b.y + SIZES.inRow, width: b.w - 1, height: SIZES.head, class: "node-head" }, g);
    const cx = b.x + b.w / 2;
    text(g, cx, b.y + SIZES.inRow + 16, c.name, "node-name", "middle");
    text(g, cx, b.y + SIZES.inRow + 30, subtitle(c), "node-sub", "middle");
    g._badge = text(g, b.x + b.w - 6, b.y + SIZES.inRow + 16, "", "node-badge", "end");
    for (const p of c.inputs) {
      const pb = box.ports.get(inPortId(c.name, p.name));
      if (!pb) continue;
      const pg = el("g", { class: "port in", "data-port": `${c.name}.${p.name}` }, g);
      el("rect", { x: pb.x, y: pb.y, width: pb.w, height: pb.h, rx: 1.5 }, pg);
      text(pg, pb.x + pb.w / 2, b.y + 13, p.name, "port-label", "middle");
    }
    for (const p of c.outputs) this.#drawOutput(g, p.topic, p.name, box.ports.get(outPortId(p.topic)), b.y + b.h);
    g.addEventListener("click", (ev) => {
      ev.stopPropagation();
      this.onSelect(c.name);
    });
    g.addEventListener("pointerenter", () => this.#focus(c.name));
    g.addEventListener("pointerleave", () => this.#focus(this.selected));
    g.addEventListener("keydown", (ev) => {
      if (ev.key === "Enter" || ev.key === " ") {
        ev.preventDefault();
        this.onSelect(c.name);
      }
    });
    this.nodes.set(c.name, g);
  }

  #drawExternal(parent, topic, b, box) {
    if (!b) return;
    const g = el("g", { class: "node external", "data-external": topic }, parent);
    el("rect", { x: b.x, y: b.y, width: b.w, height: b.h, rx: 8, class: "node-box" }, g);
    text(g, b.x + b.w / 2, b.y + 13, "external", "node-sub", "middle");
    this.#drawOutput(g, topic, topic, box.ports.get(outPortId(topic)), b.y + b.h);
  }

  /** Rates, stale and dropping ports, step counts and warnings from the current model. */
  #refresh() {
    const m = this.model;
    if (!m) return;
    for (const e of this.edges) {
      const info = m.topics.get(e.from);
      const rate = rateText(info);
      const title = `${e.from} → ${e.to}: ${rate}${info?.stale ? ", stale" : ""}${info?.dropped ? `, ${info.dropped} dropped` : ""}`;
      if (e.title.textContent !== title) e.title.textContent = title;
      if (e.g.dataset.rate !== rate) e.g.dataset.rate = rate;
      e.g.classList.toggle("stale", !!info?.stale);
      e.g.classList.toggle("dropping", !!info?.dropping);
      e.g.classList.toggle("idle", !info || info.count === 0);
    }
    for (const [topic, p] of this.ports) {
      const info = m.topics.get(topic);
      const rate = rateText(info);
      if (p.rate.textContent !== rate) p.rate.textContent = rate;
      p.g.classList.toggle("stale", !!info?.stale);
      p.g.classList.toggle("dropping", !!info?.dropping);
      p.g.classList.toggle("idle", !info || info.count === 0);
    }
    for (const c of m.components) {
      const g = this.nodes.get(c.name);
      if (!g) continue;
      const warnings = (c.warnings ?? []).reduce((n, w) => n + (w.count ?? 1), 0);
      const badge = warnings ? `⚠ ${warnings}` : "";
      if (g._badge.textContent !== badge) g._badge.textContent = badge;
      g.classList.toggle("warned", warnings > 0);
    }
  }

  #applyView() {
    const { x, y, k } = this.view;
    this.root.setAttribute("transform", `translate(${x.toFixed(1)},${y.toFixed(1)}) scale(${k.toFixed(4)})`);
  }

  #interaction() {
    const defs = el("defs", {}, this.svg);
    const marker = el("marker", { id: "arrow", viewBox: "0 0 8 8", refX: "7", refY: "4", markerWidth: "7", markerHeight: "7", orient: "auto-start-reverse" }, defs);
    el("path", { d: "M0,0.5 L8,4 L0,7.5 z", class: "arrow-head" }, marker);
    let drag = null;
    this.svg.addEventListener("pointerdown", (ev) => {
      drag = { x: ev.clientX, y: ev.clientY, vx: this.view.x, vy: this.view.y, moved: false };
    });
    window.addEventListener("pointermove", (ev) => {
      if (!drag) return;
      const dx = ev.clientX - drag.x;
      const dy = ev.clientY - drag.y;
      if (Math.abs(dx) + Math.abs(dy) > 3) drag.moved = true;
      if (!drag.moved) return;
      this.userMoved = true;
      this.view.x = drag.vx + dx;
      this.view.y = drag.vy + dy;
      this.#applyView();
    });
    window.addEventListener("pointerup", () => (drag = null));
    this.svg.addEventListener(
      "wheel",
      (ev) => {
        ev.preventDefault();
        const r = this.svg.getBoundingClientRect();
        const px = ev.clientX - r.left;
        const py = ev.clientY - r.top;
        const f = Math.exp(-ev.deltaY * 0.0015);
        const k = Math.min(4, Math.max(0.1, this.view.k * f));
        this.view.x = px - ((px - this.view.x) * k) / this.view.k;
        this.view.y = py - ((py - this.view.y) * k) / this.view.k;
        this.view.k = k;
        this.userMoved = true;
        this.#applyView();
      },
      { passive: false }
    );
    this.svg.addEventListener("dblclick", () => {
      this.userMoved = false;
      this.fit();
    });
  }
}
