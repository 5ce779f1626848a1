// The live server under hostile or careless clients, on a real run of
// graphs/examples/integrator.yaml: HTTP path traversal (raw requests, encoded variants, a
// symbolic link out of the root), malformed JSON, unknown ops, binary garbage, oversized and
// huge frames, garbage instead of a handshake, clients that disconnect mid-frame, 20 clients at
// once (the limit is 16), a client that never reads. The server answers or closes what it must
// and keeps serving; the run's recording is byte-identical to one made without --live.
//
//   node robust.mjs COHORT REPO_DIR WORK_DIR
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import net from "node:net";
import path from "node:path";
import WebSocket from "ws";
import { check, connect, fail, killAll, sleep, startCohort, waitFor } from "./lib.mjs";

const [cohort, repo, work] = process.argv.slice(2);
fs.rmSync(work, { recursive: true, force: true });
const www = path.join(work, "www");
fs.mkdirSync(path.join(www, "sub"), { recursive: true });
fs.writeFileSync(path.join(www, "index.html"), "<!doctype html><title>cohort live</title>\n");
fs.writeFileSync(path.join(work, "secret.txt"), "SECRET-OUTSIDE-THE-ROOT\n");
fs.symlinkSync("../secret.txt", path.join(www, "link"));
const liveMcap = path.join(work, "live.mcap");
const plainMcap = path.join(work, "plain.mcap");

/// One raw HTTP exchange over TCP (no client-side normalisation of the path): [status, body].
function rawRequest(port, text, { end = false } = {}) {
  return new Promise((resolve, reject) => {
    const sock = net.connect(port, "127.0.0.1");
    let data = "";
    sock.on("data", (d) => (data += d.toString("latin1")));
    sock.on("error", () => resolve([0, data]));
    sock.on("close", () => {
      const m = /^HTTP\/1\.[01] (\d{3})/.exec(data);
      resolve([m ? Number(m[1]) : 0, data.slice(data.indexOf("\r\n\r\n") + 4)]);
    });
    sock.setTimeout(5000, () => { sock.destroy(); reject(new Error(`no answer to ${JSON.stringify(text.slice(0, 60))}`)); });
    sock.write(text, "latin1");
    if (end) sock.end();
  });
}
const get = (port, target) => rawRequest(port, `GET ${target} HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n`);

/// A masked client frame (RFC 6455) with `opcode` and `payload` (Buffer).
function frame(opcode, payload) {
  const mask = Buffer.from([1, 2, 3, 4]);
  const n = payload.length;
  const head = n < 126 ? Buffer.from([0x80 | opcode, 0x80 | n])
    : n < 65536 ? Buffer.from([0x80 | opcode, 0x80 | 126, n >> 8, n & 255])
    : Buffer.concat([Buffer.from([0x80 | opcode, 0x80 | 127]), (() => { const b = Buffer.alloc(8); b.writeBigUInt64BE(BigInt(n)); return b; })()]);
  const body = Buffer.from(payload.map((b, i) => b ^ mask[i % 4]));
  return Buffer.concat([head, mask, body]);
}

/// A raw TCP WebSocket client: handshake done, nothing read unless asked.
function rawWebSocket(port) {
  return new Promise((resolve, reject) => {
    const sock = net.connect(port, "127.0.0.1");
    let head = "";
    const onData = (d) => {
      head += d.toString("latin1");
      if (head.includes("\r\n\r\n")) {
        sock.off("data", onData);
        if (!head.startsWith("HTTP/1.1 101")) reject(new Error(`handshake refused: ${head.split("\r\n")[0]}`));
        else resolve(sock);
      }
    };
    sock.on("data", onData);
    sock.on("error", reject);
    sock.write("GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n" +
      "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n" +
      "Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n\r\n");
  });
}

async function httpChecks(port) {
  let [status, body] = await get(port, "/");
  check(status === 200 && body.includes("cohort live"), `GET / gave ${status}`);
  [status] = await get(port, "/index.html?v=1");
  check(status === 200, `GET /index.html?v=1 gave ${status}`);
  for (const target of ["/missing.js", "/sub", "/sub/", "//etc/passwd"]) {
    [status] = await get(port, target);
    check(status === 404, `GET ${target} gave ${status}, expected 404`);
  }
  const traversal = ["/../../etc/passwd", "/%2e%2e/%2e%2e/etc/passwd", "/%2E%2E%2F%2E%2E%2Fetc%2Fpasswd",
    "/..%2f..%2fetc%2fpasswd", "/%252e%252e/%252e%252e/etc/passwd", "/..\\..\\etc\\passwd", "/sub/../../secret.txt",
    "/%2e%2e/secret.txt", "/link", "/./index.html", "/%00/etc/passwd", "/%zz", "../etc/passwd"];
  for (const target of traversal) {
    [status, body] = await get(port, target);
    check([400, 403, 404].includes(status), `GET ${target} gave ${status}`);
    check(!body.includes("root:") && !body.includes("SECRET"), `GET ${target} leaked: ${body.slice(0, 80)}`);
  }
  [status] = await rawRequest(port, "POST / HTTP/1.1\r\nHost: x\r\nContent-Length: 2\r\nConnection: close\r\n\r\n{}");
  check(status === 405, `POST / gave ${status}`);
  [status] = await rawRequest(port, "\x00\xff garbage that is not HTTP\r\n\r\n", { end: true });
  check(status === 0 || status >= 400, `garbage instead of HTTP gave ${status}`);
  // a WebSocket handshake without the subprotocol
  [status] = await rawRequest(port, "GET / HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n" +
    "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n");
  check(status === 400, `a handshake without foxglove.websocket.v1 gave ${status}`);
}

async function badInputChecks(url) {
  const c = connect(url);
  await waitFor(() => c.services.length === 4, "a second client's hello");
  const bad = [
    "not json{", '{"op":"nosuch"}', '{"no":"op"}', '{"op": 7}', '{"op":"subscribe","subscriptions":"x"}',
    '{"op":"subscribe","subscriptions":[{"id":1,"channelId":999}]}', '{"op":"unsubscribe","subscriptionIds":[42]}',
    "[".repeat(5000) + "]".repeat(5000), '"\\ud800"', "x".repeat(200 * 1024),
    Buffer.from([0xff, 1, 2, 3]), Buffer.from([0x02, 1]), Buffer.from([0x01, 1, 0, 0, 0, 9]),
    Buffer.from([0x02, 1, 0, 0, 0, 1, 0, 0, 0, 255, 255, 255, 255]),
  ];
  for (const m of bad) c.ws.send(m);
  await waitFor(() => c.statuses.length >= bad.length, `${bad.length} status answers (got ${c.statuses.length})`);
  check(c.statuses.every((s) => s.level >= 1), "bad input answered with warnings or errors");
  // bad service calls: unknown service, wrong encoding, not an object, bad arguments
  const send = (serviceId, encoding, text, callId) =>
    c.client.sendServiceCallRequest({ serviceId, callId, encoding, data: new TextEncoder().encode(text) });
  const step = c.services.find((s) => s.name === "step").id;
  send(99, "json", "{}", 101); send(step, "cbor", "{}", 102); send(step, "json", "[1]", 103);
  send(step, "json", '{"ticks": 0}', 104); send(step, "json", '{"ticks": 1.5}', 105); send(step, "json", "{bad", 106);
  await waitFor(() => c.failures.length >= 6, "6 service call failures");
  check(!c.closed, "bad input closed the connection");
  const state = await c.call("pause");  // still served
  check(state.paused, "pause after bad input");
  c.ws.close();

  // a frame over the hard limit (1 MiB) closes that connection (1009, or 1006 when the client is
  // still writing as the server drops the socket, never reading the rest); the server goes on
  const huge = new WebSocket(url, ["foxglove.websocket.v1"]);
  await new Promise((r) => huge.on("open", r));
  const closed = new Promise((r) => huge.on("close", (code) => r(code)));
  huge.send(Buffer.alloc(8 << 20, 0x41));
  const code = await closed;
  check(code === 1009 || code === 1006, `a huge frame closed with ${code}, expected 1009 or 1006`);
  return bad.length;
}

async function midFrameChecks(port) {
  // handshake, then half a frame header, then gone
  let s = await rawWebSocket(port);
  s.write(Buffer.from([0x81]));
  s.destroy();
  // a header promising 100 bytes, 10 of them sent
  s = await rawWebSocket(port);
  s.write(frame(1, Buffer.from("x".repeat(100))).subarray(0, 16));
  s.destroy();
  // half a handshake
  s = net.connect(port, "127.0.0.1");
  await new Promise((r) => s.on("connect", r));
  s.write("GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgr");
  s.destroy();
}

async function manyClients(url, port, channels) {
  // 20 at once next to the controller: 15 get in (16 in all), 5 are refused with 503
  const socks = Array.from({ length: 20 }, () => new WebSocket(url, ["foxglove.websocket.v1"]));
  const outcome = await Promise.all(socks.map((ws) => new Promise((r) => {
    ws.on("open", () => r("open"));
    ws.on("unexpected-response", (_req, res) => r(res.statusCode));
    ws.on("error", () => r("error"));
  })));
  const opened = socks.filter((_, i) => outcome[i] === "open");
  check(opened.length === 15, `15 of 20 clients expected in, got ${opened.length} (${outcome})`);
  check(outcome.filter((o) => o === 503).length === 5, `5 refused with 503 expected: ${outcome}`);
  const counts = opened.map(() => 0);
  opened.forEach((ws, i) => {
    ws.on("message", (d, isBinary) => { if (isBinary && d[0] === 1) counts[i]++; });
    ws.send(JSON.stringify({ op: "subscribe", subscriptions: channels.map((ch, k) => ({ id: k, channelId: ch.id })) }));
  });
  // one of them stops reading (its socket is paused); the others go on
  opened[0]._socket.pause();
  return { opened, counts };
}

async function main() {
  const run = await startCohort(cohort, ["run", "graphs/examples/integrator.yaml", "--live", "127.0.0.1:0", "--rate", "1",
    "--record", liveMcap, "--live-root", www], { cwd: repo });
  const port = Number(new URL(run.url).port);
  const ctl = connect(run.url);
  await waitFor(() => ctl.services.length === 4 && ctl.channels.length === 6, "the controller's hello");
  await ctl.call("pause");

  await httpChecks(port);
  const nBad = await badInputChecks(run.url);
  await midFrameChecks(port);
  await sleep(200);
  check((await ctl.call("pause")).paused, "the server serves on after bad input");

  const { opened, counts } = await manyClients(run.url, port, ctl.channels);
  const never = await rawWebSocket(port).then(() => fail("a 17th client got in"), (e) => e.message);
  check(/503/.test(never), `the 17th client: ${never}`);
  await ctl.call("resume");
  await sleep(1000);
  await ctl.call("pause");
  await sleep(200);
  const reading = counts.slice(1);
  check(reading.every((n) => n > 100), `every reading client got samples: ${reading}`);
  opened.slice(1, 8).forEach((ws) => ws.terminate());  // gone without a close handshake
  opened.slice(8, 12).forEach((ws) => ws.close());
  await ctl.call("rate", { rate: 0 });
  await ctl.call("resume");
  const code = await run.exited;
  check(code === 0, `cohort exited ${code}:\n${run.stderr()}`);
  opened.forEach((ws) => ws.terminate());

  execFileSync(cohort, ["run", "graphs/examples/integrator.yaml", "--record", plainMcap, "-q"], { cwd: repo });
  const a = fs.readFileSync(liveMcap), b = fs.readFileSync(plainMcap);
  check(a.equals(b), `the recording with --live and clients (${a.length} bytes) differs from the one without (${b.length})`);
  console.log(`robust: ok (HTTP traversal refused, ${nBad} bad messages answered, huge frame closed, ` +
    `mid-frame disconnects, 15 of 20 clients in and 5 refused, a client that never reads, recording byte-identical)`);
}

main().then(() => { killAll(); process.exit(0); }, (e) => { console.error(`robust: FAIL: ${e.message}`); killAll(); process.exit(1); });
