// The page's frame rate, measured from requestAnimationFrame timestamps: frames over the last
// second of wall time, and how long the page's own work in each frame took.

const WINDOW_MS = 1000;

export class FrameStats {
  constructor() {
    this.parts = {}; // part -> mean ms per frame over the last frames
    this.stamps = [];
    this.frames = 0;
    this.fps = 0;
    this.workMs = 0; // mean over the window
    this.work = [];
  }

  /** Called at the start of every frame with its rAF timestamp [ms]. */
  frame(ts) {
    this.frames++;
    this.stamps.push(ts);
    while (this.stamps.length && this.stamps[0] < ts - WINDOW_MS) this.stamps.shift();
    const n = this.stamps.length;
    this.fps = n > 1 ? ((n - 1) * 1000) / (this.stamps[n - 1] - this.stamps[0]) : 0;
  }

  /** Adds `ms` to the running mean of `part`'s time per frame [ms]. */
  part(name, ms) {
    const p = this.parts[name] ?? 0;
    this.parts[name] = p + (ms - p) / 60;
  }

  /** The time the page spent in this frame's work [ms]. */
  worked(ms) {
    this.work.push(ms);
    if (this.work.length > 120) this.work.shift();
    this.workMs = this.work.reduce((a, b) => a + b, 0) / this.work.length;
  }
}
