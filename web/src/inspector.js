// The drawer over the graph's right side: the selected component's type, process, rate, steps, warnings and
// parameters, and the latest sample of each of its ports (outputs: its own topics; inputs: the
// topic connected to them), decoded, as compact JSON. Refreshed a few times a second.
import { rateText } from "./graph_view.js";
import { inputsOf } from "./graph_model.js";

const REFRESH_MS = 250;

/** A decoded message as compact JSON: numbers to 6 significant digits, short arrays on one line. */
export function formatSample(v, indent = "") {
  if (v === null || v === undefined) return "null";
  if (typeof v === "number") return Number.isInteger(v) ? String(v) : String(Number(v.toPrecision(6)));
  if (typeof v === "bigint") return v.toString();
  if (typeof v === "string") return JSON.stringify(v);
  if (typeof v === "boolean") return String(v);
  if (ArrayBuffer.isView(v)) v = Array.from(v);
  const inner = indent + "  ";
  if (Array.isArray(v)) {
    if (!v.length) return "[]";
    const parts = v.map((e) => formatSample(e, inner));
    const flat = `[${parts.join(", ")}]`;
    return flat.length <= 72 && !flat.includes("\n") ? flat : `[\n${parts.map((p) => inner + p).join(",\n")}\n${indent}]`;
  }
  const keys = Object.keys(v);
  if (!keys.length) return "{}";
  const parts = keys.map((k) => `${k}: ${formatSample(v[k], inner)}`);
  const flat = `{${parts.join(", ")}}`;
  return flat.length <= 72 && !flat.includes("\n") ? flat : `{\n${parts.map((p) => inner + p).join(",\n")}\n${indent}}`;
}

function elt(tag, cls, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}

export class Inspector {
  /** latest(topic) -> {stamp, msg} or undefined; onClose() when the drawer is closed. */
  constructor(host, latest, onClose) {
    this.host = host;
    this.latest = latest;
    this.onClose = onClose;
    this.name = null;
    this.model = null;
    this.samples = []; // {topic, pre, meta}
    this.lastRefresh = 0;
    this.key = "";
  }

  /** Shows component `name` of `model`; null closes the drawer. */
  show(name, model) {
    this.name = name;
    this.model = model;
    this.key = "";
    this.host.hidden = name == null;
    if (name != null) this.#render();
  }

  setModel(model) {
    this.model = model;
    if (this.name) this.#render();
  }

  /** Updates the samples' text; cheap enough to call every frame (it runs every REFRESH_MS). */
  tick(now) {
    if (!this.name || now - this.lastRefresh < REFRESH_MS) return;
    this.lastRefresh = now;
    for (const s of this.samples) {
      const l = this.latest(s.topic);
      const info = this.model?.topics.get(s.topic);
      s.meta.textContent = `${rateText(info)} · ${info?.count ?? 0} samples${info?.stale ? " · stale" : ""}${info?.dropped ? ` · ${info.dropped} dropped` : ""}`;
      const text = l ? `t = ${(l.stamp / 1e9).toFixed(3)} s\n${formatSample(l.msg)}` : "nothing received yet";
      if (s.pre.textContent !== text) s.pre.textContent = text;
    }
  }

  #empty() {
    this.samples = [];
    this.host.replaceChildren(elt("h2", "panel-title", "Inspector"), elt("p", "hint", `${this.name ?? "This component"} is not in the graph now.`));
  }

  #closeButton() {
    const b = elt("button", "insp-close", "✕");
    b.type = "button";
    b.title = "close (Esc)";
    b.setAttribute("aria-label", "close the inspector");
    b.addEventListener("click", () => this.onClose());
    return b;
  }

  #render() {
    const m = this.model;
    const c = m?.components.find((x) => x.name === this.name);
    if (!c) return this.#empty();
    // Rebuild only when what is listed changed; samples update in tick().
    const key = JSON.stringify([c.name, c.type, c.process, c.rate_hz, c.steps, c.warnings, c.params, c.inputs, c.outputs, inputsOf(m, c.name)]);
    if (key === this.key) return;
    this.key = key;
    const root = [];
    const title = elt("h2", "panel-title");
    title.append(elt("span", "insp-name", c.name), elt("span", "insp-type", c.type || "component"), this.#closeButton());
    root.push(title);
    const facts = elt("dl", "facts");
    const fact = (k, v) => facts.append(elt("dt", "", k), elt("dd", "", v));
    fact("process", c.process === "" ? "(untagged)" : c.process);
    if (c.rate_hz != null) fact("rate", `${c.rate_hz} Hz`);
    if (c.feedthrough != null) fact("feedthrough", c.feedthrough ? "direct" : "none");
    if (c.steps != null) fact("steps", String(c.steps));
    root.push(facts);
    if (c.warnings?.length) {
      const ul = elt("ul", "warnings");
      for (const w of c.warnings) ul.append(elt("li", "", `${w.text}${w.count > 1 ? ` (×${w.count})` : ""}`));
      root.push(elt("h3", "", "Warnings"), ul);
    }
    this.samples = [];
    root.push(elt("h3", "", "Outputs"));
    if (!c.outputs.length) root.push(elt("p", "hint", "none"));
    for (const o of c.outputs) root.push(this.#port(o.name, o.topic, o.type, "out"));
    root.push(elt("h3", "", "Inputs"));
    const ins = inputsOf(m, c.name);
    if (!ins.length) root.push(elt("p", "hint", "none connected"));
    for (const e of ins) root.push(this.#port(e.toPort ?? "(input)", e.from, c.inputs.find((p) => p.name === e.toPort)?.type ?? "", "in"));
    root.push(elt("h3", "", "Parameters"));
    if (c.params) root.push(this.#params(c.params));
    else root.push(elt("p", "hint", "Not advertised by this server (it has no /cohort/graph channel)."));
    this.host.replaceChildren(...root);
    this.lastRefresh = 0;
    this.tick(performance.now());
  }

  #port(name, topic, type, dir) {
    const d = elt("details", `port-sample ${dir}`);
    d.open = true;
    const s = elt("summary");
    s.append(elt("span", "ps-dir", dir === "out" ? "→" : "←"), elt("span", "ps-name", name), elt("span", "ps-topic", topic));
    const meta = elt("div", "ps-meta", "");
    if (type) meta.title = type;
    const pre = elt("pre", "ps-json", "");
    pre.dataset.topic = topic;
    d.append(s, meta, pre);
    this.samples.push({ topic, pre, meta });
    return d;
  }

  #params(params) {
    const table = elt("table", "params");
    for (const k of Object.keys(params).sort()) {
      const tr = elt("tr");
      tr.append(elt("th", "", k), elt("td", "", formatSample(params[k])));
      table.append(tr);
    }
    return table;
  }
}
