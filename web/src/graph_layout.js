// Lays the graph model out with ELK (layered, top to bottom, ports on fixed positions, one
// compound node per process) in a Web Worker, and returns absolute boxes for drawing.
import ELK from "elkjs/lib/elk-api.js";

export const SIZES = {
  inRow: 17, // the input labels along the top edge [px]
  head: 36, // name and type lines
  outRow: 28, // output labels and rates along the bottom edge
  port: 8, // port square
  gap: 12, // between port cells
  padX: 12,
  minWidth: 140,
  external: 30, // height of an external topic's node, less its rate line
  groupTop: 30, // room for a process group's name
};
export const FONTS = {
  name: "600 13px system-ui, -apple-system, 'Segoe UI', sans-serif",
  sub: "11px system-ui, -apple-system, 'Segoe UI', sans-serif",
  port: "11px ui-monospace, 'SFMono-Regular', Menlo, Consolas, monospace",
  rate: "10px ui-monospace, 'SFMono-Regular', Menlo, Consolas, monospace",
};
const RATE_SAMPLE = "100.0 Hz"; // the widest rate text

let elk = null;
function engine() {
  if (!elk) elk = new ELK({ workerUrl: new URL("elk-worker.min.js", document.baseURI).href });
  return elk;
}

let ctx = null;
function textWidth(s, font) {
  if (!ctx) ctx = document.createElement("canvas").getContext("2d");
  ctx.font = font;
  return Math.ceil(ctx.measureText(s).width);
}

/** The subtitle under a component's name: its type and rate. */
export function subtitle(c) {
  const parts = [];
  if (c.type) parts.push(c.type);
  if (c.rate_hz) parts.push(`${c.rate_hz} Hz`);
  return parts.join(" · ");
}

export const nodeId = (name) => `c:${name}`;
export const externalId = (topic) => `x:${topic}`;
export const outPortId = (topic) => `o:${topic}`;
export const inPortId = (component, port) => `i:${component}.${port}`;
export const groupId = (process) => `g:${process}`;

/** Cells of one row of ports, centred in `width`: [{name, x (cell centre), w}]. */
function cells(names, widths, width) {
  const total = widths.reduce((a, w) => a + w + SIZES.gap, -SIZES.gap);
  let x = (width - total) / 2;
  return names.map((name, i) => {
    const c = { name, x: x + widths[i] / 2, w: widths[i] };
    x += widths[i] + SIZES.gap;
    return c;
  });
}

/**
 * A component as an ELK node: inputs along the top edge, outputs along the bottom (the flow
 * runs down), each port a cell wide enough for its label (and an output's rate). The cells'
 * centres are kept in `cohort` for drawing.
 */
function componentNode(c) {
  const ins = c.inputs.map((p) => p.name);
  const inW = ins.map((s) => textWidth(s, FONTS.port));
  const outW = c.outputs.map((p) => Math.max(textWidth(p.name, FONTS.port), textWidth(RATE_SAMPLE, FONTS.rate)));
  const row = (ws) => ws.reduce((a, w) => a + w + SIZES.gap, SIZES.gap);
  const width = Math.max(
    SIZES.minWidth,
    textWidth(c.name, FONTS.name) + 2 * SIZES.padX,
    textWidth(subtitle(c), FONTS.sub) + 2 * SIZES.padX,
    row(inW),
    row(outW)
  );
  const height = SIZES.inRow + SIZES.head + SIZES.outRow;
  const inCells = cells(ins, inW, width);
  const outCells = cells(c.outputs.map((p) => p.topic), outW, width);
  const half = SIZES.port / 2;
  const ports = [
    ...inCells.map((k) => ({ id: inPortId(c.name, k.name), x: k.x - half, y: -half, width: SIZES.port, height: SIZES.port, layoutOptions: { "elk.port.side": "NORTH" } })),
    ...outCells.map((k) => ({ id: outPortId(k.name), x: k.x - half, y: height - half, width: SIZES.port, height: SIZES.port, layoutOptions: { "elk.port.side": "SOUTH" } })),
  ];
  return { id: nodeId(c.name), width, height, ports, layoutOptions: { "elk.portConstraints": "FIXED_POS" } };
}

function externalNode(topic) {
  const width = Math.max(textWidth(topic, FONTS.port), textWidth(RATE_SAMPLE, FONTS.rate)) + 2 * SIZES.padX;
  const height = SIZES.external + 12;
  return {
    id: externalId(topic),
    width,
    height,
    ports: [{ id: outPortId(topic), x: width / 2 - SIZES.port / 2, y: height - SIZES.port / 2, width: SIZES.port, height: SIZES.port, layoutOptions: { "elk.port.side": "SOUTH" } }],
    layoutOptions: { "elk.portConstraints": "FIXED_POS" },
  };
}

function edgesOf(m) {
  return m.connections.map((e, i) => {
    const target = e.toPort ? inPortId(e.toComponent, e.toPort) : nodeId(e.toComponent);
    return { id: `e${i}`, sources: [outPortId(e.from)], targets: [target] };
  });
}

// Down the page: a dataflow this wide (a plant feeding every robot's chain) lays out far wider
// than tall that way, which suits a wide panel.
const ROOT_OPTIONS = {
  "elk.algorithm": "layered",
  "elk.direction": "DOWN",
  "elk.hierarchyHandling": "INCLUDE_CHILDREN",
  "elk.edgeRouting": "ORTHOGONAL",
  "elk.json.edgeCoords": "ROOT",
  "elk.layered.spacing.nodeNodeBetweenLayers": "44",
  "elk.layered.spacing.edgeNodeBetweenLayers": "10",
  "elk.layered.spacing.edgeEdgeBetweenLayers": "5",
  "elk.spacing.nodeNode": "24",
  "elk.spacing.edgeEdge": "5",
  "elk.spacing.edgeNode": "8",
  "elk.layered.nodePlacement.strategy": "NETWORK_SIMPLEX",
  "elk.layered.considerModelOrder.strategy": "NODES_AND_EDGES",
  "elk.padding": "[top=12,left=12,bottom=12,right=12]",
};

/**
 * The ELK input for model `m`: one compound node per process group holding its components;
 * external topics at the top level.
 */
export function elkGraph(m) {
  const groups = m.groups.map((g) => ({
    id: groupId(g.process),
    layoutOptions: { "elk.padding": `[top=${SIZES.groupTop},left=14,bottom=14,right=14]` },
    children: g.members.map((name) => componentNode(m.components.find((c) => c.name === name))),
  }));
  return {
    id: "root",
    layoutOptions: ROOT_OPTIONS,
    children: [...m.externals.map(externalNode), ...groups],
    edges: edgesOf(m),
  };
}

/**
 * Lays `m` out. Resolves with {width, height, groups, nodes, ports, edges}: every box in
 * absolute coordinates (ports by id; edges as polylines, by model index).
 */
export async function layout(m) {
  const out = await engine().layout(elkGraph(m));
  const boxes = { groups: [], nodes: new Map(), ports: new Map(), edges: [] };
  const walk = (n, ox, oy) => {
    const x = ox + (n.x ?? 0);
    const y = oy + (n.y ?? 0);
    if (n.id.startsWith("g:")) boxes.groups.push({ id: n.id, process: n.id.slice(2), x, y, w: n.width, h: n.height });
    else if (n.id !== "root") boxes.nodes.set(n.id, { x, y, w: n.width, h: n.height });
    for (const p of n.ports ?? []) boxes.ports.set(p.id, { x: x + p.x, y: y + p.y, w: p.width, h: p.height });
    for (const c of n.children ?? []) walk(c, x, y);
  };
  walk(out, 0, 0);
  const collect = (n) => {
    for (const e of n.edges ?? []) {
      const index = Number(e.id.slice(1));
      const points = [];
      for (const s of e.sections ?? []) {
        points.push(s.startPoint, ...(s.bendPoints ?? []), s.endPoint);
      }
      boxes.edges[index] = { points };
    }
    for (const c of n.children ?? []) collect(c);
  };
  collect(out);
  return { width: out.width, height: out.height, ...boxes };
}
