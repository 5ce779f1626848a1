// One connection to a foxglove.websocket.v1 server (cohort's live server, or any other): it
// subscribes to every advertised channel and to the connection graph, keeps the services by
// name, calls them with JSON, and reconnects a second after the socket closes.
import { FoxgloveClient } from "@foxglove/ws-protocol";

const RECONNECT_MS = 1000;
const CALL_TIMEOUT_MS = 5000;

/**
 * handlers (all optional):
 *   state(s, detail)        s: "connecting" | "open" | "closed"
 *   reset()                 a new connection opened: forget what the old one sent
 *   serverInfo(info)
 *   channels(list)          every channel advertised so far, after each advertise/unadvertise
 *   services(list)          every service advertised so far
 *   connectionGraph(g)      the latest connectionGraphUpdate, merged
 *   message(channel, stampNs, view)   view: a DataView over the message bytes
 *   time(ns)
 *   status(msg)             a status message from the server
 */
export class LiveConnection {
  constructor(url, handlers) {
    this.url = url;
    this.h = handlers;
    this.channels = new Map(); // channel id -> channel
    this.subs = new Map(); // subscription id -> channel
    this.services = new Map(); // name -> service
    this.graph = { publishedTopics: new Map(), subscribedTopics: new Map() };
    this.pending = new Map(); // call id -> {resolve, reject, timer}
    this.nextCall = 1;
    this.client = null;
    this.capabilities = [];
    this.open = false;
    this.stopped = false;
  }

  start() {
    this.stopped = false;
    this.#open();
  }

  stop() {
    this.stopped = true;
    this.client?.close();
  }

  /** Whether service `name` can be called now (advertised by the server connected to). */
  hasService(name) {
    return this.open && this.services.has(name);
  }

  /** Calls service `name` with the JSON object `args`; resolves with the parsed JSON response. */
  call(name, args = {}) {
    const svc = this.services.get(name);
    if (!svc || !this.client) return Promise.reject(new Error(`no service ${name}`));
    const callId = this.nextCall++;
    const data = new TextEncoder().encode(JSON.stringify(args));
    return new Promise((resolve, reject) => {
      const timer = setTimeout(() => {
        this.pending.delete(callId);
        reject(new Error(`${name}: no response`));
      }, CALL_TIMEOUT_MS);
      this.pending.set(callId, { resolve, reject, timer, name });
      this.client.sendServiceCallRequest({ serviceId: svc.id, callId, encoding: "json", data });
    });
  }

  #emit(name, ...args) {
    const f = this.h[name];
    if (f) f(...args);
  }

  #open() {
    this.#emit("state", "connecting", this.url);
    let ws;
    try {
      ws = new WebSocket(this.url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
    } catch (e) {
      this.#emit("state", "closed", String(e));
      this.#retry();
      return;
    }
    const client = new FoxgloveClient({ ws });
    this.client = client;
    // What the last server sent stays on view until another one answers.
    client.on("open", () => {
      this.open = true;
      this.#forget();
      this.#emit("reset");
      this.#emit("state", "open", this.url);
    });
    client.on("close", () => this.#closed(client));
    client.on("error", () => {}); // a close follows; the close says it
    client.on("serverInfo", (info) => this.#serverInfo(info));
    client.on("status", (m) => this.#emit("status", m));
    client.on("advertise", (list) => this.#advertise(list));
    client.on("unadvertise", (ids) => this.#unadvertise(ids));
    client.on("advertiseServices", (list) => this.#advertiseServices(list));
    client.on("unadvertiseServices", (ids) => this.#unadvertiseServices(ids));
    client.on("connectionGraphUpdate", (g) => this.#graphUpdate(g));
    client.on("message", (m) => this.#message(m));
    client.on("time", (t) => this.#emit("time", Number(t.timestamp)));
    client.on("serviceCallResponse", (r) => this.#response(r));
    client.on("serviceCallFailure", (f) => this.#failure(f));
  }

  #forget() {
    this.channels.clear();
    this.subs.clear();
    this.services.clear();
    this.graph = { publishedTopics: new Map(), subscribedTopics: new Map() };
    for (const p of this.pending.values()) {
      clearTimeout(p.timer);
      p.reject(new Error(`${p.name}: connection closed`));
    }
    this.pending.clear();
  }

  #closed(client) {
    if (client !== this.client) return;
    this.client = null;
    this.open = false;
    for (const p of this.pending.values()) {
      clearTimeout(p.timer);
      p.reject(new Error(`${p.name}: connection closed`));
    }
    this.pending.clear();
    this.#emit("state", "closed", this.url);
    this.#retry();
  }

  #retry() {
    if (!this.stopped) setTimeout(() => this.#open(), RECONNECT_MS);
  }

  #serverInfo(info) {
    this.capabilities = info.capabilities ?? [];
    this.#emit("serverInfo", info);
    if (this.capabilities.includes("connectionGraph")) this.client.subscribeConnectionGraph();
  }

  #advertise(list) {
    for (const ch of list) {
      if (this.channels.has(ch.id)) continue;
      this.channels.set(ch.id, ch);
      const sub = this.client.subscribe(ch.id);
      this.subs.set(sub, ch);
    }
    this.#emit("channels", [...this.channels.values()]);
  }

  #unadvertise(ids) {
    for (const id of ids) this.channels.delete(id);
    for (const [sub, ch] of this.subs) if (!this.channels.has(ch.id)) this.subs.delete(sub);
    this.#emit("channels", [...this.channels.values()]);
  }

  #advertiseServices(list) {
    for (const s of list) this.services.set(s.name, s);
    this.#emit("services", [...this.services.values()]);
  }

  #unadvertiseServices(ids) {
    for (const [name, s] of this.services) if (ids.includes(s.id)) this.services.delete(name);
    this.#emit("services", [...this.services.values()]);
  }

  #graphUpdate(g) {
    for (const t of g.publishedTopics ?? []) this.graph.publishedTopics.set(t.name, t.publisherIds);
    for (const t of g.subscribedTopics ?? []) this.graph.subscribedTopics.set(t.name, t.subscriberIds);
    for (const name of g.removedTopics ?? []) {
      this.graph.publishedTopics.delete(name);
      this.graph.subscribedTopics.delete(name);
    }
    this.#emit("connectionGraph", this.graph);
  }

  #message(m) {
    const ch = this.subs.get(m.subscriptionId);
    if (!ch) return;
    const d = m.data;
    this.#emit("message", ch, Number(m.timestamp), new DataView(d.buffer, d.byteOffset, d.byteLength));
  }

  #response(r) {
    const p = this.pending.get(r.callId);
    if (!p) return;
    this.pending.delete(r.callId);
    clearTimeout(p.timer);
    try {
      const d = r.data;
      p.resolve(JSON.parse(new TextDecoder().decode(new Uint8Array(d.buffer, d.byteOffset, d.byteLength))));
    } catch (e) {
      p.reject(e);
    }
  }

  #failure(f) {
    const p = this.pending.get(f.callId);
    if (!p) return;
    this.pending.delete(f.callId);
    clearTimeout(p.timer);
    p.reject(new Error(`${p.name}: ${f.message}`));
  }
}
