// The live protocol, end to end: `cohort run graphs/examples/integrator.yaml --live --rate 1
// --record` serves foxglove.websocket.v1; Foxglove's own client connects, checks the server's
// info, channels (omgidl schemas parsed by @foxglove/omgidl-parser), services and connection
// graph, pauses the run, subscribes to every channel, checks that nothing arrives while paused,
// that a step of 50 ticks delivers exactly those ticks' samples and moves time by 50 ms, changes
// the rate, resumes, and decodes every sample with @foxglove/omgidl-serialization against what
// the run recorded (read back with `cohort export`).
//
//   node protocol.mjs COHORT REPO_DIR WORK_DIR
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { check, connect, fail, killAll, sleep, startCohort, waitFor } from "./lib.mjs";

const [cohort, repo, work] = process.argv.slice(2);
fs.mkdirSync(work, { recursive: true });
const mcap = path.join(work, "protocol.mcap");

// integrator.yaml: who publishes what, who reads it.
const expectedGraph = {
  "rate.out": ["total"], "jitter.out": ["total"], "total.out": ["position"], "position.out": ["scaled"],
  "scaled.out": [],
};
const periodNs = { "rate.out": 10e6, "jitter.out": 10e6, "total.out": 10e6, "position.out": 10e6, "scaled.out": 100e6 };

function readCsv(file) {
  const rows = fs.readFileSync(file, "utf8").trim().split("\n").slice(1);
  const byUs = new Map();
  for (const r of rows) {
    const [t, v] = r.split(",");
    byUs.set(Math.round(Number(t) * 1e6), Number(v));
  }
  return byUs;
}

async function main() {
  const run = await startCohort(cohort, ["run", "graphs/examples/integrator.yaml", "--live", "127.0.0.1:0", "--rate", "1",
    "--record", mcap], { cwd: repo });
  const c = connect(run.url);
  await waitFor(() => c.serverInfo && c.channels.length === 6 && c.services.length === 4, "serverInfo, 6 channels, 4 services");
  const paused = await c.call("pause");
  check(paused.paused === true, `pause answered ${JSON.stringify(paused)}`);

  // serverInfo
  for (const cap of ["time", "services", "connectionGraph"])
    check(c.serverInfo.capabilities.includes(cap), `serverInfo lacks capability ${cap}: ${JSON.stringify(c.serverInfo)}`);
  check(c.serverInfo.supportedEncodings.includes("json"), "services are JSON");
  check(c.ws.protocol === "foxglove.websocket.v1", `subprotocol ${c.ws.protocol}`);

  // channels: topics, encodings, schemas that parse
  const readers = new Map();
  const graphChannel = c.channels.find((ch) => ch.topic === "/cohort/graph") ?? fail("no /cohort/graph channel");
  check(graphChannel.encoding === "json" && graphChannel.schemaEncoding === "jsonschema", "the graph channel is JSON");
  c.channels = c.channels.filter((ch) => ch !== graphChannel);
  for (const ch of c.channels) {
    check(ch.topic in expectedGraph, `unexpected channel ${ch.topic}`);
    check(ch.encoding === "cdr" && ch.schemaEncoding === "omgidl", `${ch.topic}: ${ch.encoding}/${ch.schemaEncoding}`);
    check(ch.schemaName === "cohort::msgs::Scalar", `${ch.topic}: schemaName ${ch.schemaName}`);
    readers.set(ch.id, { topic: ch.topic, reader: new MessageReader(ch.schemaName, parseIDL(ch.schema)) });
  }
  check(new Set(c.channels.map((ch) => ch.topic)).size === 5, "one channel per topic");
  for (const name of ["pause", "resume", "step", "rate"])
    check(c.services.some((s) => s.name === name && s.request?.encoding === "json"), `service ${name} advertised`);

  // connection graph
  c.client.subscribeConnectionGraph();
  await waitFor(() => c.graph, "connectionGraphUpdate");
  const pub = new Map(c.graph.publishedTopics.map((t) => [t.name, t.publisherIds]));
  const sub = new Map(c.graph.subscribedTopics.map((t) => [t.name, t.subscriberIds]));
  for (const [topic, readersOf] of Object.entries(expectedGraph)) {
    const comp = topic.split(".")[0];
    check(JSON.stringify(pub.get(topic)) === JSON.stringify([comp]), `${topic} published by ${pub.get(topic)}`);
    check(JSON.stringify(sub.get(topic) ?? []) === JSON.stringify(readersOf), `${topic} read by ${sub.get(topic)}`);
  }

  // subscribe to everything; paused: nothing arrives
  const subTopic = new Map();
  for (const ch of c.channels) subTopic.set(c.client.subscribe(ch.id), ch.id);
  await sleep(300);
  const n0 = c.messages.length;
  const t0 = c.times.at(-1);
  await sleep(500);
  check(c.messages.length === n0, `paused, yet ${c.messages.length - n0} samples arrived`);
  check(c.times.at(-1) === t0, "paused, yet time moved");

  // a step of 50 ticks: 5 samples of each 100 Hz topic, time + 50 ms (time is the latest tick run)
  const stepped = await c.call("step", { ticks: 50 });
  check(stepped.paused === true, "a step leaves the run paused");
  await waitFor(() => c.times.at(-1) === t0 + 50_000_000n, `time ${t0} + 50 ms after the step (now ${c.times.at(-1)})`);
  await sleep(300);
  const stepMsgs = c.messages.slice(n0);
  const countOf = (msgs, topic) => msgs.filter((m) => readers.get(subTopic.get(m.sub)).topic === topic).length;
  check(countOf(stepMsgs, "position.out") === 5, `a 50-tick step gave ${countOf(stepMsgs, "position.out")} position.out samples`);
  for (const m of stepMsgs) check(m.stamp > t0 && m.stamp <= t0 + 50_000_000n, `stepped sample at ${m.stamp} outside (${t0}, +50 ms]`);

  // rate, then resume to the end of the run
  const rated = await c.call("rate", { rate: 4 });
  check(rated.rate === 4, `rate answered ${JSON.stringify(rated)}`);
  const bad = c.failures.length;
  c.client.sendServiceCallRequest({ serviceId: c.services.find((s) => s.name === "rate").id, callId: 999, encoding: "json",
    data: new TextEncoder().encode('{"rate": -1}') });
  await waitFor(() => c.failures.length > bad, "a refused rate");
  await c.call("resume");
  await waitFor(() => c.closed, "the server closing at the end of the run", 20000);
  const code = await run.exited;
  check(code === 0, `cohort exited ${code}:\n${run.stderr()}`);

  // every sample decodes to what the run recorded, and none is missing after the pause
  const csvDir = path.join(work, "protocol_csv");
  fs.rmSync(csvDir, { recursive: true, force: true });
  execFileSync(cohort, ["export", mcap, "--format", "csv", "--out", csvDir], { stdio: "pipe" });
  const perTopic = new Map();
  for (const m of c.messages) {
    const { topic, reader } = readers.get(subTopic.get(m.sub));
    const recorded = (perTopic.get(topic) ?? perTopic.set(topic, { csv: readCsv(path.join(csvDir, `${topic}.csv`)), stamps: [] }).get(topic));
    const value = reader.readMessage(m.data).value;
    const us = Number(m.stamp / 1000n);
    check(recorded.csv.has(us), `${topic}: a sample at ${m.stamp} ns that the recording does not have`);
    check(recorded.csv.get(us) === value, `${topic} at ${m.stamp} ns: live ${value}, recorded ${recorded.csv.get(us)}`);
    recorded.stamps.push(m.stamp);
  }
  let total = 0;
  for (const [topic, { csv, stamps }] of perTopic) {
    const first = stamps[0];
    const expected = [...csv.keys()].filter((us) => BigInt(us) * 1000n >= first).length;
    check(stamps.length === expected, `${topic}: ${stamps.length} live samples from ${first} ns, ${expected} recorded`);
    for (let i = 1; i < stamps.length; ++i)
      check(stamps[i] - stamps[i - 1] === BigInt(periodNs[topic]), `${topic}: a gap between ${stamps[i - 1]} and ${stamps[i]}`);
    total += stamps.length;
  }
  check(perTopic.size === 5, `samples of ${perTopic.size} topics`);
  check(c.errors.length === 0, `client errors: ${c.errors.map(String)}`);
  console.log(`protocol: ok (${total} samples decoded and equal to the recording; pause, step, rate, resume; graph)`);
}

main().then(() => { killAll(); process.exit(0); }, (e) => { console.error(`protocol: FAIL: ${e.message}`); killAll(); process.exit(1); });
