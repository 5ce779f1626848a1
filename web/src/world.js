// What the field shows, kept from the decoded messages by their schema: the robots, the ball's
// truth, each robot's estimate, plans, paths, detours, modes, obstacles and collisions. The
// plant's channels are chosen as `cohort metrics` chooses them: the BallTruth channel (plant.ball
// when there are several), and the TeamStates, obstacle and collision channels of its publisher.

export const T = {
  states: "cohort::msgs::TeamStates",
  ball: "cohort::msgs::BallTruth",
  obstacles: "cohort::msgs::Obstacles",
  boxes: "cohort::msgs::Boxes",
  collisions: "cohort::msgs::CollisionLog",
  estimate: "cohort::msgs::TargetEstimate",
  merged: "cohort::msgs::MergedCovariance",
  mode: "cohort::msgs::Mode",
  switch: "cohort::msgs::ModeSwitch",
  plan: "cohort::msgs::NmpfcPlan",
  path: "cohort::msgs::Path",
  waypoint: "cohort::msgs::Waypoint",
  detour: "cohort::msgs::Detour",
  observation: "cohort::msgs::Observation",
};

const TRAIL_DT = 0.05; // trail sampling [s]
const TRAIL_MAX = 6000; // points per robot
const publisherOf = (topic) => (topic.includes(".") ? topic.slice(0, topic.lastIndexOf(".")) : "");

/** The plant's topics among `channels` (each {topic, schemaName}); "" where there is none. */
export function plantTopics(channels) {
  const of = (type) => channels.filter((c) => c.schemaName === type).map((c) => c.topic);
  const choose = (list, plant, fallback) =>
    list.find((t) => plant && publisherOf(t) === plant) ?? list.find((t) => t === fallback) ?? list[0] ?? "";
  const balls = of(T.ball);
  const ball = choose(balls, "", "plant.ball");
  const plant = ball ? publisherOf(ball) : "plant";
  return {
    ball,
    states: choose(of(T.states), plant, "plant.states"),
    obstacles: choose(of(T.obstacles), plant, "plant.obstacles"),
    boxes: choose(of(T.boxes), plant, "plant.boxes"),
    collisions: choose(of(T.collisions), plant, "plant.collisions"),
  };
}

export class World {
  constructor() {
    this.plant = { ball: "", states: "", obstacles: "", boxes: "", collisions: "" };
    this.reset();
  }

  reset() {
    this.t = 0; // latest stamp [ns]
    this.robots = new Map(); // id -> RobotState
    this.ball = null; // BallTruth
    this.discs = [];
    this.boxes = [];
    this.estimates = new Map(); // robot id -> TargetEstimate
    this.observations = new Map();
    this.plans = new Map(); // robot id -> NmpfcPlan
    this.paths = new Map(); // robot id -> Path
    this.waypoints = new Map();
    this.detours = new Map();
    this.modes = new Map(); // robot id -> Mode
    this.modeSegments = new Map(); // robot id -> [{t [s], mode, leader}] at each change
    this.switches = []; // ModeSwitch, in arrival order
    this.collisionTotal = 0;
    this.collisions = []; // {t [s], a, b, x, y, wall: performance.now() when seen}
    this.trails = new Map(); // robot id -> {t: [s], x: [], y: []}
    this.version = 0;
    this.modeVersion = 0; // changes with the modes, switches and collisions (what the timeline shows)
  }

  setPlantTopics(p) {
    this.plant = p;
  }

  /** Takes one decoded message of `schema` on `topic` stamped `t` [ns]. */
  take(topic, schema, t, msg) {
    if (t > this.t) this.t = t;
    switch (schema) {
      case T.states:
        if (topic === this.plant.states) this.#states(t, msg);
        break;
      case T.ball:
        if (topic === this.plant.ball) this.ball = msg;
        break;
      case T.obstacles:
        if (topic === this.plant.obstacles) this.discs = msg.discs ?? [];
        break;
      case T.boxes:
        if (topic === this.plant.boxes) this.boxes = msg.items ?? [];
        break;
      case T.collisions:
        if (topic === this.plant.collisions) this.#collisions(msg);
        break;
      case T.estimate:
        this.estimates.set(msg.robot_id, msg);
        break;
      case T.observation:
        this.observations.set(msg.robot_id, msg);
        break;
      case T.plan:
        this.plans.set(msg.robot_id, msg);
        break;
      case T.path:
        this.paths.set(msg.robot_id, msg);
        break;
      case T.waypoint:
        this.waypoints.set(msg.robot_id, msg);
        break;
      case T.detour:
        this.detours.set(msg.robot_id, msg);
        break;
      case T.mode:
        this.#mode(t, msg);
        break;
      case T.switch:
        this.switches.push(msg);
        this.modeVersion++;
        break;
      default:
        return;
    }
    this.version++;
  }

  /** The robot ids that some robot in Follow mode follows now. */
  leaders() {
    const s = new Set();
    for (const m of this.modes.values()) if (m.formation === 1) s.add(m.leader_id);
    return s;
  }

  /** Breaks the trails and the mode lanes at t [ns]: what follows is not continuous with it (a seek). */
  gap(t) {
    const ts = t / 1e9;
    for (const tr of this.trails.values()) {
      tr.t.push(ts);
      tr.x.push(NaN);
      tr.y.push(NaN);
    }
    for (const seg of this.modeSegments.values()) seg.push({ t: ts, mode: null, leader: 0 });
    this.version++;
    this.modeVersion++;
  }

  /** Forgets what happened after t [ns] (the run was sought back). */
  rewind(t) {
    const ts = t / 1e9;
    for (const tr of this.trails.values()) {
      let n = tr.t.length;
      while (n > 0 && tr.t[n - 1] > ts) n--;
      tr.t.length = tr.x.length = tr.y.length = n;
    }
    for (const seg of this.modeSegments.values()) while (seg.length && seg[seg.length - 1].t > ts) seg.pop();
    this.switches = this.switches.filter((s) => s.time <= ts);
    this.collisions = this.collisions.filter((c) => c.t <= ts);
    this.t = Math.min(this.t, t);
    this.version++;
    this.modeVersion++;
  }

  #states(t, msg) {
    const ts = t / 1e9;
    for (const r of msg.robots ?? []) {
      this.robots.set(r.id, r);
      let tr = this.trails.get(r.id);
      if (!tr) this.trails.set(r.id, (tr = { t: [], x: [], y: [] }));
      const last = tr.t.length ? tr.t[tr.t.length - 1] : -Infinity;
      if (ts - last >= TRAIL_DT || ts < last) {
        tr.t.push(ts);
        tr.x.push(r.pose.x);
        tr.y.push(r.pose.y);
        if (tr.t.length > TRAIL_MAX) for (const a of [tr.t, tr.x, tr.y]) a.splice(0, TRAIL_MAX / 4);
      }
    }
  }

  #mode(t, msg) {
    this.modes.set(msg.robot_id, msg);
    let seg = this.modeSegments.get(msg.robot_id);
    if (!seg) this.modeSegments.set(msg.robot_id, (seg = []));
    const last = seg[seg.length - 1];
    if (!last || last.mode !== msg.formation || last.leader !== msg.leader_id || t / 1e9 < last.t) {
      seg.push({ t: t / 1e9, mode: msg.formation, leader: msg.leader_id });
      this.modeVersion++;
    }
  }

  #collisions(msg) {
    const fresh = Math.min(msg.total - this.collisionTotal, (msg.recent ?? []).length);
    const recent = msg.recent ?? [];
    for (let i = recent.length - Math.max(fresh, 0); i < recent.length; i++) {
      const c = recent[i];
      const where = this.#contactPoint(c);
      this.collisions.push({ t: c.time, a: c.a, b: c.b, x: where.x, y: where.y, wall: performance.now() });
      this.modeVersion++;
    }
    this.collisionTotal = msg.total;
  }

  /** Where contact `c` happened: between its two bodies when both are known, else at the one known. */
  #contactPoint(c) {
    const at = (id) => {
      if (id > 0) {
        const r = this.robots.get(id);
        return r ? { x: r.pose.x, y: r.pose.y } : null;
      }
      if (id === 0) return this.ball ? this.ball.position : null;
      return null;
    };
    const a = at(c.a);
    const b = at(c.b);
    if (a && b) return { x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 };
    return a ?? b ?? { x: 0, y: 0 };
  }
}
