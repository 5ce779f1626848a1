// The paper's time series, live: per robot and per TeamStates sample, the distance, facing error
// and inner product against what the robot was told to watch then (the ball's truth in mode
// Track, or its own estimate when there is no ball truth channel; its leader in mode Follow;
// nothing for the leader itself), and det Sigma_merged of the lowest robot id whose estimator
// merged something. The same rules as tools/report/formation_series.cpp.
//
// A TeamStates sample is measured once the page has seen a message stamped later (or the run
// went quiet), so the ball, mode and estimate samples of its own tick have arrived.
import { distance, facingError, innerProduct } from "./metrics.js";

const MAX_POINTS = 20000; // per series; past it every other sample is dropped
const TRACK = 0;
const FOLLOW = 1;

/** The latest samples of one source; at(t) is the latest stamped at or before t. */
class History {
  constructor(keep = 64) {
    this.keep = keep;
    this.t = [];
    this.v = [];
  }
  push(t, v) {
    this.t.push(t);
    this.v.push(v);
    if (this.t.length > 2 * this.keep) {
      this.t.splice(0, this.keep);
      this.v.splice(0, this.keep);
    }
  }
  at(t) {
    for (let i = this.t.length - 1; i >= 0; i--) if (this.t[i] <= t) return this.v[i];
    return null;
  }
  rewind(t) {
    while (this.t.length && this.t[this.t.length - 1] > t) {
      this.t.pop();
      this.v.pop();
    }
  }
}

function halve(a) {
  let j = 0;
  for (let i = 0; i < a.length; i += 2) a[j++] = a[i];
  a.length = j;
}

export class Formation {
  constructor() {
    this.reset();
  }

  reset() {
    this.pending = []; // [t_ns, TeamStates]
    this.ball = new History();
    this.hasBallTopic = false;
    this.modes = new Map(); // robot id -> History of Mode
    this.estimates = new Map(); // robot id -> History of TargetEstimate
    this.ids = []; // robot ids in the series, sorted
    this.x = []; // [s]
    this.distance = new Map(); // id -> [m | null]
    this.facing = new Map(); // id -> [deg | null]
    this.inner = new Map(); // id -> [1 | null]
    this.merged = new Map(); // id -> {x: [s], det: [m^4]}
    this.version = 0;
    this.latest = 0; // the latest stamp seen on any channel [ns]
  }

  /** Whether the run has a BallTruth channel (Track mode then measures against the ball). */
  setBallTopic(present) {
    this.hasBallTopic = present;
  }

  seen(t) {
    if (t > this.latest) this.latest = t;
  }

  onStates(t, msg) {
    this.pending.push([t, msg]);
  }
  onBall(t, msg) {
    this.ball.push(t, msg);
  }
  onMode(t, msg) {
    this.#history(this.modes, msg.robot_id).push(t, msg);
  }
  onEstimate(t, msg) {
    this.#history(this.estimates, msg.robot_id).push(t, msg);
  }
  onMerged(t, msg) {
    if (!(msg.observers > 0)) return;
    let s = this.merged.get(msg.robot_id);
    if (!s) this.merged.set(msg.robot_id, (s = { x: [], det: [] }));
    s.x.push(t / 1e9);
    s.det.push(msg.det > 0 ? msg.det : null);
    if (s.x.length > MAX_POINTS) {
      halve(s.x);
      halve(s.det);
    }
    this.version++;
  }

  /** Each robot's latest measured values: {id: {distance [m], facing [deg], inner}} (null: none yet). */
  finals() {
    const last = (a) => {
      for (let i = a.length - 1; i >= 0; i--) if (a[i] !== null) return a[i];
      return null;
    };
    const out = {};
    for (const id of this.ids) out[id] = { distance: last(this.distance.get(id)), facing: last(this.facing.get(id)), inner: last(this.inner.get(id)) };
    return out;
  }

  /** The det Sigma_merged series shown: the lowest robot id that merged something. */
  mergedSeries() {
    const ids = [...this.merged.keys()].filter((id) => this.merged.get(id).x.length).sort((a, b) => a - b);
    return ids.length ? { id: ids[0], ...this.merged.get(ids[0]) } : null;
  }

  /** Measures the pending samples stamped before the latest stamp seen (all of them if `all`). */
  flush(all = false) {
    let n = 0;
    while (n < this.pending.length && (all || this.pending[n][0] < this.latest)) n++;
    if (n === 0) return;
    for (const [t, msg] of this.pending.splice(0, n)) this.#measure(t, msg);
    this.version++;
  }

  /** Breaks every series at t [ns] (a seek): the plots draw no line across it. */
  gap(t) {
    this.flush(true);
    const ts = t / 1e9;
    this.x.push(ts);
    for (const m of [this.distance, this.facing, this.inner]) for (const a of m.values()) a.push(null);
    for (const s of this.merged.values()) {
      s.x.push(ts);
      s.det.push(null);
    }
    this.version++;
  }

  /** Forgets everything after t [ns] (the run was sought back). */
  rewind(t) {
    this.pending = this.pending.filter(([s]) => s <= t);
    this.ball.rewind(t);
    for (const h of this.modes.values()) h.rewind(t);
    for (const h of this.estimates.values()) h.rewind(t);
    const ts = t / 1e9;
    let n = this.x.length;
    while (n > 0 && this.x[n - 1] > ts) n--;
    this.x.length = n;
    for (const m of [this.distance, this.facing, this.inner]) for (const a of m.values()) a.length = n;
    for (const s of this.merged.values()) {
      let k = s.x.length;
      while (k > 0 && s.x[k - 1] > ts) k--;
      s.x.length = k;
      s.det.length = k;
    }
    this.latest = Math.min(this.latest, t);
    this.version++;
  }

  #history(map, id) {
    let h = map.get(id);
    if (!h) map.set(id, (h = new History()));
    return h;
  }

  #addRobot(id) {
    this.ids.push(id);
    this.ids.sort((a, b) => a - b);
    for (const m of [this.distance, this.facing, this.inner]) m.set(id, new Array(this.x.length).fill(null));
  }

  /** What robot `r` watches at t in frame `robots`: {position, velocity} or null. */
  #reference(t, r, robots) {
    const mode = this.modes.get(r.id)?.at(t);
    if (mode && mode.formation === FOLLOW) {
      if (mode.leader_id === r.id) return null;
      const l = robots.find((o) => o.id === mode.leader_id);
      return l ? { p: { x: l.pose.x, y: l.pose.y }, v: { x: l.velocity.vx, y: l.velocity.vy } } : null;
    }
    if (this.hasBallTopic) {
      const b = this.ball.at(t);
      return b && b.present ? { p: b.position, v: b.velocity } : null;
    }
    const e = this.estimates.get(r.id)?.at(t);
    return e && e.visible ? { p: e.position, v: e.velocity } : null;
  }

  #measure(t, msg) {
    const robots = msg.robots ?? [];
    for (const r of robots) if (!this.distance.has(r.id)) this.#addRobot(r.id);
    this.x.push(t / 1e9);
    const seen = new Set();
    for (const r of robots) {
      seen.add(r.id);
      const ref = this.#reference(t, r, robots);
      const pose = r.pose;
      this.distance.get(r.id).push(ref ? distance(pose, ref.p) : null);
      this.facing.get(r.id).push(ref ? (facingError(pose, ref.p) * 180) / Math.PI : null);
      this.inner.get(r.id).push(ref ? innerProduct(pose, ref.p, ref.v) : null);
    }
    for (const id of this.ids) {
      if (seen.has(id)) continue;
      for (const m of [this.distance, this.facing, this.inner]) m.get(id).push(null);
    }
    if (this.x.length > MAX_POINTS) {
      halve(this.x);
      for (const m of [this.distance, this.facing, this.inner]) for (const a of m.values()) halve(a);
    }
  }
}

export { TRACK, FOLLOW };
