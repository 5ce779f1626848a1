// Shared by the live-server tests: start `cohort run ... --live 127.0.0.1:0` and learn its URL,
// connect Foxglove's own client, wait for events. Every process started here is killed on every
// path (killAll runs on exit, on uncaught errors and on signals).
import { spawn } from "node:child_process";
import wsProtocol from "@foxglove/ws-protocol";
import WebSocket from "ws";

const { FoxgloveClient } = wsProtocol;

const children = new Set();
export function killAll() {
  for (const c of children) if (c.exitCode === null && c.signalCode === null) c.kill("SIGKILL");
  children.clear();
}
process.on("exit", killAll);
for (const sig of ["SIGINT", "SIGTERM"]) process.on(sig, () => { killAll(); process.exit(130); });

export function fail(message) {
  throw new Error(message);
}
export function check(cond, message) {
  if (!cond) fail(message);
}
export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/// Waits until pred() holds, polling every 10 ms; fails with `what` after timeoutMs.
export async function waitFor(pred, what, timeoutMs = 10000) {
  const end = Date.now() + timeoutMs;
  while (!pred()) {
    if (Date.now() > end) fail(`timed out waiting for ${what}`);
    await sleep(10);
  }
}

/// Starts `cohort ARGS`; resolves when it printed its live URL. exited: a promise of the exit code.
export async function startCohort(cohort, args, { cwd } = {}) {
  const proc = spawn(cohort, args, { cwd, stdio: ["ignore", "pipe", "pipe"] });
  children.add(proc);
  let stderr = "";
  let url = null;
  proc.stderr.on("data", (d) => {
    stderr += d.toString();
    const m = /^live: .*?(ws:\/\/[^\s;)]+)/m.exec(stderr);
    if (m && !url) url = m[1];
  });
  proc.stdout.on("data", () => {});
  const exited = new Promise((resolve) => proc.on("exit", (code, signal) => resolve(code ?? `signal ${signal}`)));
  const start = Date.now();
  while (!url) {
    if (proc.exitCode !== null) fail(`cohort exited (${proc.exitCode}) before serving:\n${stderr}`);
    if (Date.now() - start > 30000) fail(`cohort printed no live URL:\n${stderr}`);
    await sleep(10);
  }
  return { proc, url, exited, stderr: () => stderr };
}

/// A FoxgloveClient on `url` with everything it receives kept.
export function connect(url) {
  const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  const client = new FoxgloveClient({ ws });
  const s = {
    ws, client, serverInfo: null, channels: [], services: [], graph: null, statuses: [], failures: [],
    messages: [], times: [], responses: new Map(), closed: false, errors: [],
  };
  client.on("serverInfo", (i) => (s.serverInfo = i));
  client.on("advertise", (c) => s.channels.push(...c));
  client.on("advertiseServices", (v) => s.services.push(...v));
  client.on("connectionGraphUpdate", (g) => (s.graph = g));
  client.on("status", (m) => s.statuses.push(m));
  client.on("serviceCallFailure", (m) => s.failures.push(m));
  client.on("message", (m) => s.messages.push({ sub: m.subscriptionId, stamp: m.timestamp, data: new Uint8Array(m.data.buffer, m.data.byteOffset, m.data.byteLength).slice() }));
  client.on("time", (t) => s.times.push(t.timestamp));
  client.on("serviceCallResponse", (r) => s.responses.set(r.callId, JSON.parse(new TextDecoder().decode(r.data))));
  client.on("error", (e) => s.errors.push(e));
  client.on("close", () => (s.closed = true));
  let nextCall = 1;
  /// Calls the service `name` with JSON `args`; resolves with its JSON response.
  s.call = async (name, args = {}) => {
    const svc = s.services.find((v) => v.name === name) ?? fail(`no service ${name}`);
    const callId = nextCall++;
    client.sendServiceCallRequest({ serviceId: svc.id, callId, encoding: "json", data: new TextEncoder().encode(JSON.stringify(args)) });
    await waitFor(() => s.responses.has(callId) || s.failures.some((f) => f.callId === callId), `the ${name} response`);
    const failure = s.failures.find((f) => f.callId === callId);
    if (failure) fail(`${name} failed: ${failure.message}`);
    return s.responses.get(callId);
  };
  return s;
}
