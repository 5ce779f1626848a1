// The page's models without a browser: the graph model from a graph channel message (processes
// as groups, connections split at the component, external topics) and from the advertised
// channels; the structure key that decides a new layout; the live formation series against
// values worked out by hand.
//   node model.mjs COHORT REPO WEB OUT (as the browser tests; only REPO is read)
import { join } from "node:path";
import { pathToFileURL } from "node:url";

const repo = process.argv[3];
const src = (f) => import(pathToFileURL(join(repo, "web", "src", f)).href);
const { modelFromGraphMessage, modelFromAdvertised, structureKey } = await src("graph_model.js");
const { Formation } = await src("formation.js");
const { wrap } = await src("metrics.js");

let failed = 0;
function check(cond, what) {
  if (!cond) {
    failed++;
    console.error(`FAIL: ${what}`);
  }
}
const near = (a, b) => Math.abs(a - b) < 1e-12;

// --- the graph channel -------------------------------------------------------------------------
const port = (name, type = "T") => ({ name, type });
const graph = {
  time_ns: 5e9,
  paused: false,
  rate: 1,
  graph_file: "g.yaml",
  components: [
    { name: "sim", type: "omni_plant", process: "world", rate_hz: 100, inputs: [port("commands")], outputs: [{ ...port("states"), topic: "sim.states" }], params: { walls: true } },
    { name: "nmpfc", type: "nmpfc", process: "robot_1", rate_hz: 10, inputs: [port("team"), port("target")], outputs: [{ ...port("cmd"), topic: "nmpfc.cmd" }] },
    { name: "nmpfc_b", type: "nmpfc", process: "robot_2", rate_hz: 10, inputs: [port("team")], outputs: [{ ...port("cmd"), topic: "nmpfc_b.cmd" }] },
    { name: "probe", type: "stamp_probe", process: "", rate_hz: 10, inputs: [port("in")], outputs: [] },
  ],
  connections: [
    { from: "sim.states", to: "nmpfc.team" },
    { from: "sim.states", to: "nmpfc_b.team" },
    { from: "nmpfc.cmd", to: "sim.commands" },
    { from: "nmpfc_b.cmd", to: "sim.commands" },
    { from: "camera.target", to: "nmpfc.target" },
    { from: "sim.states", to: "probe.in" },
  ],
  topics: [
    { topic: "sim.states", type: "T", count: 500, rate_hz: 100, last_ns: 5e9, stale: false, dropped: 0 },
    { topic: "nmpfc.cmd", type: "T", count: 50, rate_hz: 10, last_ns: 5e9, stale: false, dropped: 0 },
    { topic: "nmpfc_b.cmd", type: "T", count: 0, rate_hz: 0, last_ns: -1, stale: true, dropped: 0 },
    { topic: "camera.target", type: "T", count: 20, rate_hz: 4, last_ns: 5e9, stale: false, dropped: 3 },
  ],
  replay: { start_ns: 0, end_ns: 10e9 },
};
const m = modelFromGraphMessage(graph);
check(m.source === "graph", "the graph message's model says where it came from");
check(JSON.stringify(m.groups.map((g) => [g.process, g.members])) === JSON.stringify([["", ["probe"]], ["robot_1", ["nmpfc"]], ["robot_2", ["nmpfc_b"]], ["world", ["sim"]]]), `groups by process: ${JSON.stringify(m.groups)}`);
const to = m.connections.map((e) => `${e.from}>${e.toComponent}/${e.toPort}`);
check(to.includes("sim.states>nmpfc_b/team"), `a component named like another's prefix keeps its inputs: ${to}`);
check(to.includes("nmpfc.cmd>sim/commands") && to.includes("camera.target>nmpfc/target"), `connections split at the component: ${to}`);
check(JSON.stringify(m.externals) === JSON.stringify(["camera.target"]), `the external topic: ${m.externals}`);
check(m.publisher.get("nmpfc_b.cmd") === "nmpfc_b" && !m.publisher.has("camera.target"), "who publishes each topic");
check(m.topics.get("camera.target").dropped === 3 && m.replay.end_ns === 10e9 && m.components[0].params.walls === true, "topics, replay and parameters carried over");
const busier = structuredClone(graph);
busier.topics[0].count = 900;
busier.components[1].steps = 77;
check(structureKey(modelFromGraphMessage(busier)) === structureKey(m), "new counts and steps keep the layout");
const rewired = structuredClone(graph);
rewired.connections.pop();
check(structureKey(modelFromGraphMessage(rewired)) !== structureKey(m), "a connection less lays the graph out again");
const moved = structuredClone(graph);
moved.components[3].process = "robot_2";
check(structureKey(modelFromGraphMessage(moved)) !== structureKey(m), "a component in another process lays the graph out again");

// --- the advertised channels and connection graph ----------------------------------------------
const channels = [
  { id: 1, topic: "sim.states", schemaName: "cohort::msgs::TeamStates" },
  { id: 2, topic: "nmpfc.cmd", schemaName: "cohort::msgs::BodyVelocity" },
  { id: 3, topic: "rec.ball", schemaName: "cohort::msgs::BallTruth" },
  { id: 4, topic: "/cohort/graph", schemaName: "cohort.Graph" },
];
const cg = {
  publishedTopics: new Map([["sim.states", ["sim"]], ["nmpfc.cmd", ["nmpfc"]]]),
  subscribedTopics: new Map([["sim.states", ["nmpfc", "probe"]], ["nmpfc.cmd", ["sim"]]]),
};
const a = modelFromAdvertised(channels, cg);
check(a.source === "advertised" && a.components.map((c) => c.name).sort().join() === "nmpfc,probe,sim", `components from the connection graph: ${a.components.map((c) => c.name)}`);
check(a.components.find((c) => c.name === "sim").outputs[0].name === "states", "an output port named from its topic");
check(a.connections.length === 3 && a.connections.every((e) => e.toPort === null), "connections to components (no input names)");
check(JSON.stringify(a.externals) === JSON.stringify(["rec.ball"]), `a channel nobody publishes is external, the graph channel is not drawn: ${a.externals}`);

// --- the formation series ----------------------------------------------------------------------
const f = new Formation();
f.setBallTopic(true);
const robot = (id, x, y, theta, vx = 0, vy = 0) => ({ id, pose: { x, y, theta }, velocity: { vx, vy, w: 0 } });
const t1 = 1e9;
f.onMode(t1, { robot_id: 1, formation: 0, leader_id: 0 });
f.onMode(t1, { robot_id: 2, formation: 1, leader_id: 1 });
f.onMode(t1, { robot_id: 3, formation: 1, leader_id: 3 });
f.onBall(t1, { present: true, position: { x: 3, y: 4 }, velocity: { x: 0, y: 1 } });
f.onStates(t1, { robots: [robot(1, 0, 0, 0), robot(2, -1, 0, Math.PI, 0.5, 0), robot(3, 9, 9, 0)] });
f.seen(t1);
f.flush();
check(f.x.length === 0, "a TeamStates sample waits for a later stamp (its tick's other samples)");
f.seen(t1 + 1e6);
f.flush();
check(f.x.length === 1 && f.x[0] === 1, "then it is measured");
check(near(f.distance.get(1)[0], 5) && near(f.facing.get(1)[0], (Math.atan2(4, 3) * 180) / Math.PI) && near(f.inner.get(1)[0], 0.8), "Track: against the ball's truth");
check(near(f.distance.get(2)[0], 1) && near(f.facing.get(2)[0], 180) && near(f.inner.get(2)[0], 0), "Follow: against the leader (who stands still)");
check(f.distance.get(3)[0] === null, "the leader itself has no sample");
f.onBall(2e9, { present: false, position: { x: 0, y: 0 }, velocity: { x: 0, y: 0 } });
f.onStates(2e9, { robots: [robot(1, 0, 0, 0)] });
f.flush(true);
check(f.x.length === 2 && f.distance.get(1)[1] === null && f.distance.get(2)[1] === null, "no ball, no sample; a robot missing from a frame has none");
f.onMerged(2e9, { robot_id: 2, observers: 2, det: 1e-5 });
f.onMerged(2e9, { robot_id: 1, observers: 0, det: 1 });
f.onMerged(3e9, { robot_id: 1, observers: 1, det: 2e-5 });
check(f.mergedSeries().id === 1 && f.mergedSeries().det.join() === "0.00002", "det Sigma_merged of the lowest robot that merged something");
f.rewind(1.5e9);
check(f.x.length === 1 && f.mergedSeries() === null, "a seek back forgets what came after");
check(near(wrap(Math.PI), Math.PI) && near(wrap(-Math.PI), Math.PI) && near(wrap(3 * Math.PI / 2), -Math.PI / 2), "angles wrap into (-pi, pi]");

console.log(failed ? `web_model: ${failed} checks failed` : "web_model: PASS");
process.exit(failed ? 1 : 0);
