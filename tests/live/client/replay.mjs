// cohort replay --live, end to end, on a 6 s recording of Simulation 1:
// - a dry replay advertises the recorded channels (decodable with their recorded schemas), the
//   seek service and the recording's graph; a seek ahead and a seek back each deliver, on every
//   channel, the latest recorded sample at or before the time sought, equal to the recording
//   (read back with `cohort export`), and the graph's counts start over with a seek back;
// - a replay --graph with --record seeks ahead to samples equal to an uninterrupted replay's,
//   refuses a seek back, and records the same bytes as a replay without --live;
// - a replay --graph without --record seeks back and ahead to samples equal to the uninterrupted
//   replay's at those times;
// - seeks with bad arguments (negative, past the end, not a number, not whole, missing) get a
//   clear failure and the replay serves on.
//
//   node replay.mjs COHORT REPO_DIR WORK_DIR
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { check, connect, fail, killAll, sleep, startCohort, waitFor } from "./lib.mjs";

const [cohort, repo, work] = process.argv.slice(2);
fs.rmSync(work, { recursive: true, force: true });
fs.mkdirSync(work, { recursive: true });
const rec = path.join(work, "sim1.mcap");
const graph = "graphs/examples/replay_estimators.yaml";
const S = 1_000_000_000;
const seconds = 6;  // the recording's length: a replay at rate 1 lasts long enough to be paused

/// Rows of every channel of a recording: topic -> [{ns, row: {column: text}}] in time order.
function exportCsv(mcap, dir) {
  execFileSync(cohort, ["export", mcap, "--format", "csv", "--out", dir], { stdio: "pipe" });
  const out = new Map();
  for (const f of fs.readdirSync(dir)) {
    const [head, ...rows] = fs.readFileSync(path.join(dir, f), "utf8").trim().split("\n");
    const cols = head.split(",");
    out.set(f.replace(/\.csv$/, ""), rows.map((r) => {
      const v = r.split(",");
      return { ns: BigInt(Math.round(Number(v[0]) * 1e9)), row: Object.fromEntries(cols.slice(1).map((c, i) => [c, v[i + 1]])) };
    }));
  }
  return out;
}

/// A decoded message as `cohort export` flattens it: "a.b.0.c" -> value.
function flatten(v, prefix = "", out = {}) {
  if (v !== null && typeof v === "object" && !(v instanceof Uint8Array && false)) {
    const entries = ArrayBuffer.isView(v) || Array.isArray(v) ? Array.from(v).map((x, i) => [i, x]) : Object.entries(v);
    for (const [k, x] of entries) flatten(x, prefix ? `${prefix}.${k}` : `${k}`, out);
  } else {
    out[prefix] = typeof v === "boolean" ? (v ? 1 : 0) : v;
  }
  return out;
}

/// Every column of the recorded row equals the decoded sample.
function sameAsRecorded(topic, decoded, row) {
  const flat = flatten(decoded);
  let n = 0;
  for (const [col, text] of Object.entries(row)) {
    if (!(col in flat)) continue;
    const live = flat[col];
    const same = typeof live === "string" ? live === text : Number(live) === Number(text) || (Number.isNaN(Number(live)) && text === "nan");
    check(same, `${topic}.${col}: live ${live}, recorded ${text}`);
    ++n;
  }
  check(n > 0 || Object.keys(row).length === 0, `${topic}: no recorded column found in the live sample (${Object.keys(flat).slice(0, 5)})`);
}

/// Connects, pauses and subscribes to every channel; returns the client and its readers.
async function attach(url) {
  const c = connect(url);
  await waitFor(() => c.services.some((s) => s.name === "seek") && c.channels.length > 1, "the replay's hello");
  await c.call("pause");
  const byTopic = new Map(), bySub = new Map();
  for (const ch of c.channels) {
    const reader = ch.encoding === "cdr" ? new MessageReader(ch.schemaName, parseIDL(ch.schema)) : null;
    const sub = c.client.subscribe(ch.id);
    bySub.set(sub, ch.topic);
    byTopic.set(ch.topic, { ch, reader, sub });
  }
  await sleep(200);
  return { c, byTopic, bySub };
}

/// Seeks to t [ns] and returns the samples then received: topic -> the last one {stamp, data}.
async function seek(a, t) {
  const from = a.c.messages.length;
  const r = await a.c.call("seek", { time_ns: t });
  check(r.time_ns === t && r.paused === true, `seek ${t} answered ${JSON.stringify(r)}`);
  await sleep(150);
  const got = new Map();
  for (const m of a.c.messages.slice(from)) got.set(a.bySub.get(m.sub), m);
  return got;
}

/// The samples after a seek to t are, channel by channel, the recorded latest at or before t.
function checkLatest(a, got, rows, t, topics) {
  let checked = 0;
  for (const topic of topics) {
    const recorded = (rows.get(topic) ?? fail(`no export of ${topic}`)).filter((r) => r.ns <= BigInt(t)).at(-1);
    const m = got.get(topic);
    if (!recorded) {
      check(!m, `${topic}: a sample after the seek to ${t} though none was recorded by then`);
      continue;
    }
    check(m, `${topic}: nothing after the seek to ${t} (recorded latest at ${recorded.ns})`);
    check(m.stamp === recorded.ns, `${topic}: after the seek to ${t} the sample at ${m.stamp}, recorded latest at ${recorded.ns}`);
    sameAsRecorded(topic, a.byTopic.get(topic).reader.readMessage(m.data), recorded.row);
    ++checked;
  }
  return checked;
}

const graphMessages = (a) => a.c.messages.filter((m) => a.bySub.get(m.sub) === "/cohort/graph").map((m) => JSON.parse(new TextDecoder().decode(m.data)));

async function badSeeks(a) {
  const seekId = a.c.services.find((s) => s.name === "seek").id;
  const bad = ['{"time_ns": -1}', `{"time_ns": ${seconds * S + 1}}`, '{"time_ns": "x"}', '{"time_ns": 1.5}', "{}", '{"time_ns": 1e300}', "[1]"];
  const before = a.c.failures.length;
  bad.forEach((text, i) => a.c.client.sendServiceCallRequest({ serviceId: seekId, callId: 9000 + i, encoding: "json", data: new TextEncoder().encode(text) }));
  await waitFor(() => a.c.failures.length >= before + bad.length, `${bad.length} refused seeks`);
  const msgs = a.c.failures.slice(before).map((f) => f.message);
  check(msgs.every((m) => /seek|JSON object/.test(m)), `refusals: ${msgs}`);
  check(msgs[0].includes(`outside the replay, 0 .. ${seconds * S} ns`) && /outside/.test(msgs[1]) && /whole number/.test(msgs[2]), `refusals say why: ${msgs}`);
  return bad.length;
}

async function dryReplay(rows) {
  const run = await startCohort(cohort, ["replay", rec, "--live", "127.0.0.1:0"], { cwd: repo });
  const a = await attach(run.url);
  const topics = [...a.byTopic.keys()].filter((t) => t !== "/cohort/graph");
  check(JSON.stringify([...topics].sort()) === JSON.stringify([...rows.keys()].sort()), `dry replay channels ${topics}`);
  check(a.c.serverInfo.metadata.recording === rec, `serverInfo metadata ${JSON.stringify(a.c.serverInfo.metadata)}`);
  let n = checkLatest(a, await seek(a, 1.5 * S), rows, 1.5 * S, topics);
  n += checkLatest(a, await seek(a, 0.5 * S), rows, 0.5 * S, topics);  // back
  n += checkLatest(a, await seek(a, 2 * S + 5_000_000), rows, 2 * S + 5_000_000, topics);  // between samples
  await seek(a, 0.5 * S);
  await waitFor(() => graphMessages(a).some((g) => g.time_ns === 0.5 * S), "a graph message at the time sought", 3000);
  const g = graphMessages(a).filter((x) => x.time_ns === 0.5 * S).at(-1);
  check(g.replay?.start_ns === 0 && g.replay?.end_ns === seconds * S && g.rate === 1, `replay range ${JSON.stringify(g.replay)}, rate ${g.rate}`);
  check(g.components.length === 10 && g.connections.length > 0, `the recording's graph: ${g.components.length} components`);
  const states = g.topics.find((t) => t.topic === "plant.states");
  check(states.count === 51 && states.last_ns === 0.5 * S, `plant.states after seeking back to 0.5 s: ${JSON.stringify(states)}`);
  const nBad = await badSeeks(a);
  await seek(a, 5.9 * S);  // still served
  await a.c.call("rate", { rate: 0 });
  await a.c.call("resume");
  check((await run.exited) === 0, `dry replay exited badly:\n${run.stderr()}`);
  return [n, nBad];
}

async function graphReplay(outRows, { record }) {
  const args = ["replay", rec, "--graph", graph, "--live", "127.0.0.1:0"];
  if (record) args.push("--record", record);
  const run = await startCohort(cohort, args, { cwd: repo });
  const a = await attach(run.url);
  const outputs = [...outRows.keys()];
  const fed = ["plant.states", "plant.obstacles", "vision_1.observation", "vision_2.observation", "vision_3.observation"];
  for (const t of [...outputs, ...fed]) check(a.byTopic.has(t), `replay --graph serves ${t}`);
  let n = 0;
  const times = record ? [1 * S, 2 * S, 2.5 * S] : [2 * S, 1 * S, 2.5 * S, 0.2 * S];
  for (const t of times) n += checkLatest(a, await seek(a, t), outRows, t, outputs);
  if (record) {
    const failures = a.c.failures.length;
    a.c.client.sendServiceCallRequest({ serviceId: a.c.services.find((s) => s.name === "seek").id, callId: 777, encoding: "json",
      data: new TextEncoder().encode(JSON.stringify({ time_ns: 1 * S })) });
    await waitFor(() => a.c.failures.length > failures, "a seek back refused while recording");
    check(/refused while recording/.test(a.c.failures.at(-1).message), `seek back while recording: ${a.c.failures.at(-1).message}`);
  } else {
    await badSeeks(a);
  }
  await a.c.call("rate", { rate: 0 });
  await a.c.call("resume");
  check((await run.exited) === 0, `replay --graph exited badly:\n${run.stderr()}`);
  return n;
}

async function main() {
  execFileSync(cohort, ["run", "graphs/paper/sim1_convergence.yaml", "--duration", String(seconds), "--record", rec, "-q"], { cwd: repo });
  const rows = exportCsv(rec, path.join(work, "rec_csv"));
  const plain = path.join(work, "plain.mcap");
  execFileSync(cohort, ["replay", rec, "--graph", graph, "--rate", "0", "--record", plain, "-q"], { cwd: repo, stdio: "pipe" });
  const outRows = exportCsv(plain, path.join(work, "plain_csv"));

  const [nDry, nBad] = await dryReplay(rows);
  const live = path.join(work, "live.mcap");
  const nRec = await graphReplay(outRows, { record: live });
  const a = fs.readFileSync(live), b = fs.readFileSync(plain);
  check(a.equals(b), `replay --graph --record with --live and seeks (${a.length} bytes) differs from without (${b.length})`);
  const nBack = await graphReplay(outRows, {});
  console.log(`replay: ok (dry: ${nDry} channel samples after seeks equal to the recording, ${nBad} bad seeks refused; ` +
    `--graph: ${nRec} after seeks ahead while recording, the recording byte-identical; ${nBack} after seeks back and ahead ` +
    `equal to an uninterrupted replay)`);
}

main().then(() => { killAll(); process.exit(0); }, (e) => { console.error(`replay: FAIL: ${e.message}`); killAll(); process.exit(1); });
