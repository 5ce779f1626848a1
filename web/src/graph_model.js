// The running graph as the page draws it: components (grouped by process) with their ports,
// connections from a topic to a component's input, and each topic's figures. Built from the
// graph channel (`/cohort/graph`, the whole graph) when the server advertises it, else from the
// advertised channels and the connection graph (components, outputs and who reads each topic,
// without input port names, parameters or rates).

export const GRAPH_TOPIC = "/cohort/graph";

/** The component of `to` ("component.port") among `names`, and the port name. */
function splitEndpoint(to, names) {
  for (const n of names) if (to.startsWith(n + ".")) return { component: n, port: to.slice(n.length + 1) };
  const dot = to.indexOf(".");
  return dot < 0 ? { component: to, port: null } : { component: to.slice(0, dot), port: to.slice(dot + 1) };
}

/** A model from one graph channel message (CONTRACT: the graph channel). */
export function modelFromGraphMessage(g) {
  const components = (g.components ?? []).map((c) => ({
    name: c.name,
    type: c.type ?? "",
    process: c.process ?? "",
    rate_hz: c.rate_hz ?? null,
    feedthrough: c.feedthrough ?? null,
    params: c.params ?? null,
    inputs: (c.inputs ?? []).map((p) => ({ name: p.name, type: p.type ?? "" })),
    outputs: (c.outputs ?? []).map((p) => ({ name: p.name, type: p.type ?? "", topic: p.topic ?? `${c.name}.${p.name}` })),
    steps: c.steps ?? null,
    warnings: c.warnings ?? [],
  }));
  const names = components.map((c) => c.name).sort((a, b) => b.length - a.length);
  const connections = (g.connections ?? []).map((e) => {
    const to = splitEndpoint(e.to, names);
    return { from: e.from, toComponent: to.component, toPort: to.port };
  });
  const topics = new Map();
  for (const t of g.topics ?? []) topics.set(t.topic, t);
  return finish([...topics.keys()], {
    source: "graph",
    components,
    connections,
    topics,
    time_ns: g.time_ns ?? null,
    paused: g.paused ?? null,
    rate: g.rate ?? null,
    graph_file: g.graph_file ?? "",
    replay: g.replay ?? null,
  });
}

/**
 * A model from what every foxglove.websocket.v1 server advertises: `channels` (the topics)
 * and `graph` (LiveConnection.graph: topic -> publisher ids, topic -> subscriber ids).
 */
export function modelFromAdvertised(channels, graph) {
  const byName = new Map();
  const component = (name) => {
    let c = byName.get(name);
    if (!c) {
      c = { name, type: "", process: "", rate_hz: null, feedthrough: null, params: null, inputs: [], outputs: [], steps: null, warnings: [] };
      byName.set(name, c);
    }
    return c;
  };
  const connections = [];
  for (const ch of channels) {
    if (ch.topic.startsWith("/")) continue;
    const pubs = graph.publishedTopics.get(ch.topic) ?? [];
    for (const p of pubs) {
      const port = ch.topic.startsWith(p + ".") ? ch.topic.slice(p.length + 1) : ch.topic;
      component(p).outputs.push({ name: port, type: ch.schemaName, topic: ch.topic });
    }
    for (const s of graph.subscribedTopics.get(ch.topic) ?? []) {
      component(s);
      connections.push({ from: ch.topic, toComponent: s, toPort: null });
    }
  }
  const m = finish(channels.map((ch) => ch.topic).filter((t) => !t.startsWith("/")), {
    source: "advertised",
    components: [...byName.values()],
    connections,
    topics: new Map(),
    time_ns: null,
    paused: null,
    rate: null,
    graph_file: "",
    replay: null,
  });
  return m;
}

/**
 * Adds what both sources derive alike: who publishes each topic, the external topics (those of
 * `topics` and of the connections that no component publishes: a recording's, DDS's), the groups.
 */
function finish(topics, m) {
  m.publisher = new Map(); // topic -> component name
  for (const c of m.components) for (const o of c.outputs) m.publisher.set(o.topic, c.name);
  m.externals = [...new Set([...m.connections.map((e) => e.from), ...topics].filter((t) => !m.publisher.has(t)))].sort();
  const groups = new Map();
  for (const c of m.components) {
    if (!groups.has(c.process)) groups.set(c.process, []);
    groups.get(c.process).push(c.name);
  }
  m.groups = [...groups.entries()].map(([process, members]) => ({ process, members }));
  m.groups.sort((a, b) => a.process.localeCompare(b.process));
  return m;
}

/** A string that changes exactly when what is drawn of the graph's structure changes. */
export function structureKey(m) {
  const parts = m.components.map(
    (c) =>
      `${c.process}/${c.name}:${c.type}@${c.rate_hz}|${c.inputs.map((p) => p.name).join(",")}|${c.outputs.map((p) => p.topic).join(",")}`
  );
  parts.sort();
  const edges = m.connections.map((e) => `${e.from}>${e.toComponent}.${e.toPort}`).sort();
  return parts.join(";") + "#" + edges.join(";") + "#" + m.externals.join(",");
}

/** The component that reads from the connection `e`, and the input it reads into (or null). */
export function inputsOf(m, name) {
  return m.connections.filter((e) => e.toComponent === name);
}
