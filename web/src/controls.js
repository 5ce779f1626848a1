// Run controls in the header: pause/resume, step N ticks, the rate, and for a replay a timeline
// slider that seeks. They call the server's services (pause, resume, step, rate, seek) and show
// the run state from the responses and the graph channel. Keys: space pauses or resumes, "."
// steps.

const RATES = [
  [0, "max"],
  [0.1, "0.1×"],
  [0.25, "0.25×"],
  [0.5, "0.5×"],
  [1, "1×"],
  [2, "2×"],
  [5, "5×"],
  [10, "10×"],
];
const STEPS = [1, 10, 100, 1000];
const SEEK_HOLD_MS = 800; // the slider follows the run again this long after it was let go

export class Controls {
  /**
   * dom: {pause, step, ticks, rate, state, seekBox, seek, seekLabel}; conn: a LiveConnection;
   * seekHooks: {before(), after(reachedNs)} around each seek.
   */
  constructor(dom, conn, seekHooks) {
    this.dom = dom;
    this.conn = conn;
    this.seekHooks = seekHooks;
    this.state = { paused: null, rate: null, time_ns: null };
    this.replay = null;
    this.seekHeld = 0;
    this.error = "";
    for (const [v, label] of RATES) dom.rate.append(new Option(label, String(v)));
    for (const n of STEPS) dom.ticks.append(new Option(`${n} tick${n > 1 ? "s" : ""}`, String(n)));
    dom.rate.value = "1";
    dom.pause.addEventListener("click", () => this.togglePause());
    dom.step.addEventListener("click", () => this.step());
    dom.rate.addEventListener("change", () => this.#call("rate", { rate: Number(dom.rate.value) }));
    dom.seek.addEventListener("input", () => {
      this.seekHeld = performance.now();
      dom.seekLabel.textContent = `${(Number(dom.seek.value) / 1000).toFixed(2)} s`;
    });
    dom.seek.addEventListener("change", () => this.seek(Number(dom.seek.value) * 1e6));
    window.addEventListener("keydown", (ev) => {
      if (ev.target instanceof HTMLInputElement || ev.target instanceof HTMLSelectElement) return;
      if (ev.key === " ") {
        ev.preventDefault();
        this.togglePause();
      } else if (ev.key === ".") this.step();
    });
    this.#render();
  }

  togglePause() {
    return this.#call(this.state.paused ? "resume" : "pause", {});
  }

  step() {
    return this.#call("step", { ticks: Number(this.dom.ticks.value) });
  }

  seek(timeNs) {
    this.seekHeld = performance.now();
    this.seekHooks.before();
    return this.#call("seek", { time_ns: Math.round(timeNs) }).then((r) => {
      if (r) this.seekHooks.after(r.time_ns ?? timeNs);
      return r;
    });
  }

  /** The run state the graph channel reported: {paused, rate, time_ns}, and its replay range. */
  setRunState(s, replay) {
    if (s.paused != null) this.state.paused = s.paused;
    if (s.rate != null) this.state.rate = s.rate;
    if (s.time_ns != null) this.state.time_ns = s.time_ns;
    this.replay = replay ?? null;
    this.#render();
  }

  /** Simulated time from the server's time messages [ns]. */
  setTime(ns) {
    this.state.time_ns = ns;
    this.#renderSeek();
  }

  /** Shows the controls the server offers (after advertiseServices). */
  servicesChanged() {
    this.#render();
  }

  async #call(name, args) {
    try {
      const r = await this.conn.call(name, args);
      this.error = "";
      this.setRunState(r, this.replay);
      return r;
    } catch (e) {
      this.error = String(e.message ?? e);
      this.#render();
      return null;
    }
  }

  #render() {
    const { dom, conn, state } = this;
    dom.pause.disabled = !conn.hasService("pause") || !conn.hasService("resume");
    dom.step.disabled = !conn.hasService("step");
    dom.ticks.disabled = dom.step.disabled;
    dom.rate.disabled = !conn.hasService("rate");
    dom.pause.textContent = state.paused ? "Resume" : "Pause";
    dom.pause.setAttribute("aria-pressed", state.paused ? "true" : "false");
    if (state.rate != null && document.activeElement !== dom.rate) {
      const v = String(state.rate);
      if (![...dom.rate.options].some((o) => o.value === v)) dom.rate.append(new Option(`${state.rate}×`, v));
      dom.rate.value = v;
    }
    const run = state.paused == null ? "" : state.paused ? "paused" : "running";
    dom.state.textContent = this.error ? this.error : run;
    dom.state.dataset.state = this.error ? "error" : run;
    this.#renderSeek();
  }

  #renderSeek() {
    const { dom, replay } = this;
    const show = !!replay && this.conn.hasService("seek");
    dom.seekBox.hidden = !show;
    if (!show) return;
    dom.seek.min = String(replay.start_ns / 1e6);
    dom.seek.max = String(replay.end_ns / 1e6);
    dom.seek.step = "10";
    if (performance.now() - this.seekHeld > SEEK_HOLD_MS && this.state.time_ns != null) {
      dom.seek.value = String(this.state.time_ns / 1e6);
      dom.seekLabel.textContent = `${(this.state.time_ns / 1e9).toFixed(2)} s`;
    }
  }
}
