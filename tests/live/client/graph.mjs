// The live graph channel, end to end, on `cohort run graphs/paper/sim1_convergence.yaml --live
// --rate 1 --duration 8`: /cohort/graph is advertised (json, cohort.Graph, a JSON Schema of
// draft 2020-12), its first message comes on subscribing, every message follows the schema, its
// components (name, type, rate, every parameter of the type) and connections are those of
// `cohort graph --dot` and `cohort components TYPE`, counts and steps grow, plant.states runs at
// the plant's rate, pausing shows, and the last message is the end of the run. Then the page
// bundle: found next to the executable (<exe dir>/web, <exe dir>/../share/cohort/web), served
// at http://ADDR:PORT/ and named in the printed line, or said to be missing.
//
//   node graph.mjs COHORT REPO_DIR WORK_DIR
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { check, connect, fail, killAll, sleep, startCohort, waitFor } from "./lib.mjs";

const [cohort, repo, work] = process.argv.slice(2);
const graphFile = "graphs/paper/sim1_convergence.yaml";

/// Checks `v` against the subset of JSON Schema the cohort.Graph schema uses; throws naming the path.
function validate(schema, v, root = schema, at = "$") {
  if (schema.$ref) return validate(schema.$ref.split("/").slice(1).reduce((s, k) => s[k], root), v, root, at);
  if (schema.oneOf) {
    const ok = schema.oneOf.filter((s) => { try { validate(s, v, root, at); return true; } catch { return false; } });
    check(ok.length === 1, `${at}: matches ${ok.length} of oneOf`);
    return;
  }
  const type = v === null ? "null" : Array.isArray(v) ? "array" : Number.isInteger(v) ? "integer" : typeof v;
  const want = schema.type;
  if (want) check(want === type || (want === "number" && type === "integer"), `${at}: ${type}, schema says ${want}`);
  if (schema.minimum !== undefined) check(v >= schema.minimum, `${at}: ${v} < ${schema.minimum}`);
  if (schema.exclusiveMinimum !== undefined) check(v > schema.exclusiveMinimum, `${at}: ${v} <= ${schema.exclusiveMinimum}`);
  if (type === "object") {
    for (const k of schema.required ?? []) check(k in v, `${at}: no "${k}"`);
    for (const [k, x] of Object.entries(v)) {
      const sub = schema.properties?.[k];
      if (!sub) check(schema.additionalProperties !== false, `${at}: "${k}" is not in the schema`);
      else validate(sub, x, root, `${at}.${k}`);
    }
  }
  if (type === "array" && schema.items) v.forEach((x, i) => validate(schema.items, x, root, `${at}[${i}]`));
}

/// Components (name -> {type, rate}) and connections ("a.out -> b.in") of `cohort graph --dot`.
function dotGraph() {
  const dot = execFileSync(cohort, ["graph", graphFile, "--dot"], { cwd: repo, encoding: "utf8" });
  const components = new Map(), connections = new Set();
  for (const m of dot.matchAll(/^ {2}"([^"]+)" \[label="[^\\]+\\n(\S+) @ (\S+) Hz"/gm))
    components.set(m[1], { type: m[2], rate: Number(m[3]) });
  for (const m of dot.matchAll(/^ {2}"([^"]+)" -> "([^"]+)" \[label="(\S+) -> (\S+)"\]/gm))
    connections.add(`${m[1]}.${m[3]} -> ${m[2]}.${m[4]}`);
  return { components, connections };
}

/// The parameter names of a component type, from `cohort components TYPE`.
function paramNames(type) {
  const text = execFileSync(cohort, ["components", type], { encoding: "utf8" });
  const lines = text.split("\n");
  const from = lines.findIndex((l) => l.startsWith("  parameters:"));
  const names = [];
  for (const l of lines.slice(from + 1)) {
    const m = /^ {4}(\S+)/.exec(l);
    if (!m) break;
    names.push(m[1]);
  }
  return names.sort();
}

const decode = (m) => JSON.parse(new TextDecoder().decode(m.data));

async function main() {
  const run = await startCohort(cohort, ["run", graphFile, "--live", "127.0.0.1:0", "--rate", "1", "--duration", "8"], { cwd: repo });
  const c = connect(run.url);
  await waitFor(() => c.channels.some((ch) => ch.topic === "/cohort/graph"), "the graph channel");
  const ch = c.channels.find((x) => x.topic === "/cohort/graph");
  check(ch.encoding === "json" && ch.schemaName === "cohort.Graph" && ch.schemaEncoding === "jsonschema",
    `graph channel ${ch.encoding}/${ch.schemaName}/${ch.schemaEncoding}`);
  const schema = JSON.parse(ch.schema);
  check(schema.$schema === "https://json-schema.org/draft/2020-12/schema", `schema dialect ${schema.$schema}`);

  const sub = c.client.subscribe(ch.id);
  const t0 = Date.now();
  await waitFor(() => c.messages.some((m) => m.sub === sub), "the first graph message", 2000);
  check(Date.now() - t0 < 400, `the first graph message came ${Date.now() - t0} ms after subscribing`);
  await sleep(1300);
  const first = decode(c.messages.filter((m) => m.sub === sub).at(-1));
  await sleep(1000);
  const msgs = c.messages.filter((m) => m.sub === sub);
  const second = decode(msgs.at(-1));
  for (const m of msgs) validate(schema, decode(m));
  check(msgs.length >= 4, `${msgs.length} graph messages in 2.3 s (about every 0.5 s expected)`);

  // topology: as cohort graph and cohort components say
  const dot = dotGraph();
  check(second.graph_file === graphFile, `graph_file ${second.graph_file}`);
  check(second.components.length === dot.components.size, `${second.components.length} components, dot has ${dot.components.size}`);
  const types = new Map();
  for (const comp of second.components) {
    const d = dot.components.get(comp.name) ?? fail(`component ${comp.name} is not in cohort graph`);
    check(d.type === comp.type && d.rate === comp.rate_hz, `${comp.name}: ${comp.type} @ ${comp.rate_hz}, dot ${d.type} @ ${d.rate}`);
    types.set(comp.type, types.get(comp.type) ?? paramNames(comp.type));
    const names = Object.keys(comp.params).sort();
    check(JSON.stringify(names) === JSON.stringify(types.get(comp.type)), `${comp.name}: params ${names} vs ${types.get(comp.type)}`);
    for (const o of comp.outputs) check(o.topic === `${comp.name}.${o.name}`, `${comp.name}: output topic ${o.topic}`);
  }
  const conns = new Set(second.connections.map((x) => `${x.from} -> ${x.to}`));
  check(conns.size === dot.connections.size && [...conns].every((x) => dot.connections.has(x)),
    `connections differ from cohort graph: ${[...conns].filter((x) => !dot.connections.has(x))} / ${[...dot.connections].filter((x) => !conns.has(x))}`);
  const channelTopics = c.channels.map((x) => x.topic).filter((t) => t !== "/cohort/graph").sort();
  check(JSON.stringify(second.topics.map((t) => t.topic).sort()) === JSON.stringify(channelTopics), "one topic per data channel");

  // counts grow; plant.states at the plant's rate; steps follow time
  const plant = second.components.find((x) => x.type === "omni_plant");
  const states = (g) => g.topics.find((t) => t.topic === `${plant.name}.states`);
  check(second.time_ns > first.time_ns, `time ${first.time_ns} -> ${second.time_ns}`);
  check(states(second).count > states(first).count, `plant.states count ${states(first).count} -> ${states(second).count}`);
  check(second.time_ns >= 1e9 && states(second).rate_hz === plant.rate_hz, `plant.states at ${states(second).rate_hz} Hz, the plant steps at ${plant.rate_hz} Hz`);
  check(!states(second).stale && states(second).last_ns <= second.time_ns && states(second).dropped === 0, JSON.stringify(states(second)));
  check(plant.steps === states(second).count, `the plant stepped ${plant.steps} times and published ${states(second).count} states`);
  for (const comp of second.components) {
    const expected = Math.floor(second.time_ns / (1e9 / comp.rate_hz)) + 1;
    check(comp.steps === expected, `${comp.name}: ${comp.steps} steps at ${second.time_ns} ns, expected ${expected}`);
  }
  check(second.paused === false && second.rate === 1 && second.replay === null, "a run at rate 1, not a replay");

  // pausing shows in the graph
  await c.call("pause");
  const n = c.messages.length;
  await waitFor(() => c.messages.slice(n).some((m) => m.sub === sub && decode(m).paused), "a graph message saying paused", 2000);
  await c.call("rate", { rate: 4 });
  await c.call("resume");
  await waitFor(() => c.closed, "the end of the run", 20000);
  const code = await run.exited;
  check(code === 0, `cohort exited ${code}:\n${run.stderr()}`);
  const last = decode(c.messages.filter((m) => m.sub === sub).at(-1));
  check(last.time_ns === 8e9 && states(last).count === 801, `the last message: time ${last.time_ns}, ${states(last).count} states`);
  check(c.errors.length === 0, `client errors: ${c.errors.map(String)}`);
  return `graph: ok (${msgs.length} messages in 2.3 s following the schema; ${second.components.length} components and ` +
    `${conns.size} connections as cohort graph says; plant.states at ${plant.rate_hz} Hz; pause shown; last at the end; ` +
    `the page bundle served from beside the executable or its share/, or said to be missing)`;
}

/// A copy of cohort at `exe` with a page bundle at `bundle` (none when null): what it prints and serves.
async function pageCheck(exe, bundle) {
  fs.mkdirSync(path.dirname(exe), { recursive: true });
  fs.copyFileSync(cohort, exe);
  fs.chmodSync(exe, 0o755);
  if (bundle) {
    fs.mkdirSync(bundle, { recursive: true });
    fs.writeFileSync(path.join(bundle, "index.html"), "<!doctype html><title>cohort page</title>\n");
  }
  const run = await startCohort(exe, ["run", "graphs/examples/integrator.yaml", "--live", "127.0.0.1:0", "--duration", "5"], { cwd: repo });
  const line = run.stderr().split("\n").find((l) => l.startsWith("live: "));
  const page = /http:\/\/127\.0\.0\.1:\d+\//.exec(line)?.[0];
  let body = null;
  if (page) body = await (await fetch(page)).text();
  run.proc.kill("SIGINT");
  await run.exited;
  return { line, page, body };
}

async function pages() {
  fs.rmSync(work, { recursive: true, force: true });
  const beside = await pageCheck(path.join(work, "build", "cohort"), path.join(work, "build", "web"));
  check(beside.page && beside.body.includes("cohort page") && beside.line.includes("ws://"), `<exe dir>/web: ${beside.line}`);
  const installed = await pageCheck(path.join(work, "inst", "bin", "cohort"), path.join(work, "inst", "share", "cohort", "web"));
  check(installed.page && installed.body.includes("cohort page"), `<exe dir>/../share/cohort/web: ${installed.line}`);
  const none = await pageCheck(path.join(work, "bare", "cohort"), null);
  check(!none.page && /no page: no web bundle/.test(none.line) && none.line.includes("ws://"), `no bundle: ${none.line}`);
}

main().then(async (summary) => { await pages(); console.log(summary); }).then(() => { killAll(); process.exit(0); }, (e) => { console.error(`graph: FAIL: ${e.message}`); killAll(); process.exit(1); });
