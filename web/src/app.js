// The live page: connects to the server that served it (or ?ws=URL), decodes every channel, and
// drives the graph, the inspector, the field, the plots, the timeline and the controls from one
// requestAnimationFrame loop. window.cohortStats has the frame rate and what was drawn (tests
// and bench/web_fps.mjs read it).
import { LiveConnection } from "./connection.js";
import { Decoders } from "./decode.js";
import { TopicStats } from "./topic_stats.js";
import { GRAPH_TOPIC, modelFromGraphMessage, modelFromAdvertised } from "./graph_model.js";
import { GraphView } from "./graph_view.js";
import { Inspector } from "./inspector.js";
import { World, plantTopics, T } from "./world.js";
import { Formation } from "./formation.js";
import { FieldView } from "./field_view.js";
import { Plots } from "./plots.js";
import { Timeline } from "./timeline.js";
import { Controls } from "./controls.js";
import { FrameStats } from "./frame_stats.js";

const MODEL_MS = 500; // how often the graph's figures are redrawn
const GRAPH_WAIT_MS = 2000; // for the graph channel's first message before drawing without it
const QUIET_MS = 100; // no message for this long: measure the last TeamStates sample anyway

const $ = (id) => document.getElementById(id);

function serverUrl() {
  const q = new URLSearchParams(location.search).get("ws");
  if (q) return q;
  if (!location.host) return "ws://127.0.0.1:8765";
  return `${location.protocol === "https:" ? "wss" : "ws"}://${location.host}`;
}

const s = {
  channels: [],
  graphMsg: null,
  model: null,
  modelDirty: true,
  modelAt: 0,
  prevTopics: new Map(),
  latest: new Map(), // topic -> {stamp, msg}
  lastTime: -1,
  lastMessageWall: 0,
  messages: 0,
  decodeMs: 0, // spent taking messages in, in all
  clock: "",
  seekFrom: 0, // where the last seek left [ns]
  channelsAt: 0, // when the first channels were advertised [ms]
  selected: null,
};

const decoders = new Decoders();
const topicStats = new TopicStats();
const world = new World();
const formation = new Formation();
const frames = new FrameStats();
const field = new FieldView($("field"));
const plots = new Plots($("plots"), formation);
const timeline = new Timeline($("timeline"), $("events"));
const inspector = new Inspector($("inspector"), (topic) => s.latest.get(topic), () => select(null));
const graphView = new GraphView($("graph"), (name) => select(name));

const conn = new LiveConnection(serverUrl(), {
  state: (st, detail) => {
    controls.servicesChanged();
    $("conn").dataset.state = st;
    $("conn").textContent = st === "open" ? detail : st === "connecting" ? `connecting to ${detail}…` : `disconnected (${detail}); retrying`;
  },
  reset: () => reset(),
  serverInfo: (info) => {
    $("server").textContent = info.name && info.name !== "cohort" ? info.name : "";
    if (info.metadata?.graph) $("graph-file").textContent = info.metadata.graph;
  },
  channels: (list) => {
    if (!s.channels.length) s.channelsAt = performance.now();
    s.channels = list;
    const p = plantTopics(list);
    world.setPlantTopics(p);
    formation.setBallTopic(!!p.ball);
    s.modelDirty = true;
  },
  services: () => controls.servicesChanged(),
  connectionGraph: () => (s.modelDirty = true),
  message: (ch, stamp, view) => onMessage(ch, stamp, view),
  time: (ns) => onTime(ns),
});

const controls = new Controls(
  { pause: $("pause"), step: $("step"), ticks: $("ticks"), rate: $("rate"), state: $("run-state"), seekBox: $("seek-box"), seek: $("seek"), seekLabel: $("seek-label") },
  conn,
  {
    // The series break where the seek leaves; a seek back then forgets what follows its target.
    before: () => {
      s.seekFrom = Math.max(s.lastTime, world.t);
      world.gap(s.seekFrom);
      formation.gap(s.seekFrom);
    },
    after: (ns) => {
      if (ns < s.seekFrom) rewind(ns);
    },
  }
);

function reset() {
  s.channels = [];
  decoders.clear();
  topicStats.clear();
  world.reset();
  formation.reset();
  s.latest.clear();
  s.graphMsg = null;
  s.prevTopics.clear();
  s.lastTime = -1;
  s.modelDirty = true;
}

/** Forgets what the page holds after t [ns]: the run was sought back. */
function rewind(t) {
  world.rewind(t);
  formation.rewind(t);
  topicStats.rewind(t);
  s.lastTime = t;
}

function onTime(ns) {
  if (s.lastTime >= 0 && ns < s.lastTime) rewind(ns);
  s.lastTime = ns;
  formation.seen(ns);
  controls.setTime(ns);
}

function onMessage(ch, stamp, view) {
  const t0 = performance.now();
  try {
    take(ch, stamp, view);
  } finally {
    s.decodeMs += performance.now() - t0;
  }
}

function take(ch, stamp, view) {
  const msg = decoders.decode(ch, view);
  if (msg === undefined) return;
  s.messages++;
  s.lastMessageWall = performance.now();
  if (ch.topic === GRAPH_TOPIC) return onGraph(msg);
  topicStats.add(ch.topic, stamp);
  s.latest.set(ch.topic, { stamp, msg });
  formation.seen(stamp);
  const schema = ch.schemaName;
  if (schema === T.states && ch.topic === world.plant.states) formation.onStates(stamp, msg);
  else if (schema === T.ball && ch.topic === world.plant.ball) formation.onBall(stamp, msg);
  else if (schema === T.mode) formation.onMode(stamp, msg);
  else if (schema === T.estimate) formation.onEstimate(stamp, msg);
  else if (schema === T.merged) formation.onMerged(stamp, msg);
  world.take(ch.topic, schema, stamp, msg);
}

function onGraph(g) {
  s.graphMsg = g;
  s.modelDirty = true;
  controls.setRunState({ paused: g.paused, rate: g.rate, time_ns: g.time_ns }, g.replay);
  if (g.graph_file) $("graph-file").textContent = g.graph_file;
  const plant = (g.components ?? []).find((c) => c.type === "omni_plant" && world.plant.ball.startsWith(`${c.name}.`)) ?? (g.components ?? []).find((c) => c.type === "omni_plant");
  if (plant?.params) field.setPlantParams(plant.params);
  const nmpfc = (g.components ?? []).find((c) => c.type === "nmpfc" && c.params && c.params.d_val != null);
  plots.setReference(nmpfc ? nmpfc.params.d_val : null);
}

/** The model from the graph channel when the server has one, else from what it advertised. */
function buildModel(now) {
  let m;
  if (s.graphMsg) {
    m = modelFromGraphMessage(s.graphMsg);
    for (const [topic, info] of m.topics) {
      const prev = s.prevTopics.get(topic);
      info.dropping = prev ? info.dropped > prev.dropped : info.dropped > 0;
      // Shown stale: the server says so and nothing came in the last simulated second. A topic
      // published slower than its producer steps (obstacles once a second from a 100 Hz plant)
      // is stale most of the time by the server's rule; one that never published has no data.
      info.stale = info.stale && info.count > 0 && !(info.rate_hz > 0);
    }
    s.prevTopics = new Map([...m.topics].map(([k, v]) => [k, v]));
  } else {
    m = modelFromAdvertised(s.channels, conn.graph);
    const t = Math.max(s.lastTime, world.t);
    for (const ch of s.channels) if (!ch.topic.startsWith("/")) m.topics.set(ch.topic, topicStats.info(ch.topic, t));
  }
  $("graph-note").textContent =
    m.source === "graph"
      ? `${m.components.length} components, ${m.connections.length} connections`
      : `${m.components.length} components, ${m.connections.length} connections, from the advertised channels (no ${GRAPH_TOPIC}: no input names, parameters or server-side rates)`;
  $("graph-note").title = $("graph-note").textContent;
  s.model = m;
  s.modelAt = now;
  s.modelDirty = false;
  graphView.setModel(m);
  inspector.setModel(m);
}

/**
 * Whether the graph channel is advertised but has not sent its first message yet (it is sent on
 * subscribing): the page waits for it a little rather than lay out the advertised graph first.
 */
function awaitingGraph(now) {
  return !s.graphMsg && now - s.channelsAt < GRAPH_WAIT_MS && s.channels.some((c) => c.topic === GRAPH_TOPIC);
}

function select(name) {
  s.selected = name;
  graphView.select(name);
  inspector.show(name, s.model);
}

const drawn = { world: -1, modes: -1 };
function frame(ts) {
  frames.frame(ts);
  const t0 = performance.now();
  formation.flush(t0 - s.lastMessageWall > QUIET_MS);
  const flashing = world.collisions.length && t0 - world.collisions[world.collisions.length - 1].wall < 3000;
  let t1 = performance.now();
  frames.part("series", t1 - t0);
  if (world.version !== drawn.world || flashing || field.dirty) {
    field.draw(world);
    field.dirty = false;
    drawn.world = world.version;
  }
  let t2 = performance.now();
  frames.part("field", t2 - t1);
  const dt = frames.stamps.length > 1 ? ts - frames.stamps[frames.stamps.length - 2] : 16.7;
  const plotted = plots.update(t2, dt);
  t1 = performance.now();
  frames.part("plots", t1 - t2);
  // The timeline shares the plots' time axis: it redraws with them, or when a mode changed.
  if (plotted || world.modeVersion !== drawn.modes) {
    timeline.draw(world, plots.frame());
    drawn.modes = world.modeVersion;
  }
  t2 = performance.now();
  frames.part("timeline", t2 - t1);
  if (t2 - s.modelAt > MODEL_MS && (s.modelDirty || !s.graphMsg) && !awaitingGraph(t2)) buildModel(t2);
  inspector.tick(t2);
  const clock = `t = ${(Math.max(s.lastTime, world.t, 0) / 1e9).toFixed(2)} s`;
  if (clock !== s.clock) $("sim-time").textContent = s.clock = clock;
  if (frames.frames % 15 === 0) $("fps").textContent = `${frames.fps.toFixed(0)} fps`;
  t1 = performance.now();
  frames.part("graph+inspector", t1 - t2);
  frames.worked(t1 - t0);
  publishStats();
  requestAnimationFrame(frame);
}

function publishStats() {
  const m = s.model;
  window.cohortStats = {
    fps: frames.fps,
    frames: frames.frames,
    frameTs: frames.stamps[frames.stamps.length - 1] ?? 0,
    workMs: frames.workMs,
    parts: frames.parts,
    decodeMs: s.decodeMs,
    fieldDraws: field.draws,
    plotDraws: plots.draws,
    plotPoints: plots.points(),
    plotLastS: formation.x.at(-1) ?? null,
    mergedPoints: formation.mergedSeries()?.x.length ?? 0,
    finals: frames.frames % 10 === 0 || !window.cohortStats ? formation.finals() : window.cohortStats.finals,
    mergedLast: formation.mergedSeries()?.det.at(-1) ?? null,
    messages: s.messages,
    decodeFailures: decoders.failures,
    connected: $("conn").dataset.state === "open",
    simTimeNs: s.lastTime,
    graphSource: m?.source ?? null,
    layouts: graphView.laidOut,
    components: m?.components.length ?? 0,
    connections: m?.connections.length ?? 0,
    robots: field.drawn.robots,
    ball: field.drawn.ball,
    fieldTimeNs: field.drawn.t,
    switches: world.switches.length,
    collisions: world.collisionTotal,
  };
}

window.addEventListener("keydown", (ev) => {
  if (ev.key === "Escape" && s.selected) select(null);
});

conn.start();
requestAnimationFrame(frame);
