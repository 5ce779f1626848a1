// The live page against `cohort run graphs/demo.yaml --live`: it loads from the server; every
// component and connection of the graph (as `cohort graph --dot` wires it) is drawn with its
// names as text; the robots move on the field; the plots grow; a click on a component shows its
// ports' latest samples. Screenshots go to the artifacts folder.
import { run, startBrowser, startCohort, openPage, stats, waitStats, screenshot, dotGraph, check, sleep } from "./lib.mjs";

run("web_page", async ({ cohort, repo, web, out }) => {
  const graph = dotGraph(cohort, repo, "graphs/demo.yaml");
  await startBrowser();
  const c = await startCohort(cohort, ["run", "graphs/demo.yaml", "--live", "127.0.0.1:0", "--live-root", web, "--duration", "120"], repo);
  const page = await openPage(c.url);
  check((await page.title()) === "cohort live", `the page at ${c.url} is not the live page: title '${await page.title()}'`);

  // The graph: every component, every connection, every output port that feeds one.
  await waitStats(page, (s) => s.connected && s.layouts > 0 && s.components >= graph.components.length && s.connections >= graph.connections.length, "the graph to be laid out", 40000);
  const drawn = await page.evaluate(() => ({
    source: window.cohortStats.graphSource,
    components: Object.fromEntries([...document.querySelectorAll("g.node[data-component]")].map((e) => [e.dataset.component, e.textContent])),
    edges: [...document.querySelectorAll("g.edge")].map((e) => ({ from: e.dataset.from, to: e.dataset.to, toComponent: e.dataset.toComponent })),
    topics: [...document.querySelectorAll(".port[data-topic]")].map((e) => e.dataset.topic),
  }));
  for (const name of graph.components) {
    check(name in drawn.components, `component ${name} is not drawn (drawn: ${Object.keys(drawn.components).join(", ")})`);
    check(drawn.components[name].includes(name), `component ${name} is drawn without its name as text`);
  }
  check(Object.keys(drawn.components).length === graph.components.length, `drawn ${Object.keys(drawn.components).length} components, the graph has ${graph.components.length}`);
  for (const e of graph.connections) {
    const hit = drawn.edges.filter((d) => d.from === e.from && d.toComponent === e.toComponent && (drawn.source !== "graph" || d.to === e.toPort));
    check(hit.length >= 1, `connection ${e.from} -> ${e.toPort} is not drawn`);
    check(drawn.topics.includes(e.from), `output port ${e.from} is not drawn`);
  }
  // The advertised connection graph names consumers, not their inputs: two connections from one
  // topic into two inputs of one component are one edge there.
  const distinct = new Set(graph.connections.map((e) => (drawn.source === "graph" ? `${e.from}>${e.toPort}` : `${e.from}>${e.toComponent}`)));
  check(drawn.edges.length === distinct.size, `drawn ${drawn.edges.length} edges, the graph has ${distinct.size}`);
  console.log(`graph (${drawn.source}): ${graph.components.length} components and ${graph.connections.length} connections drawn`);

  // The field and the plots move (after the kick at 6 s the team follows the rolling ball; before
  // it, converged robots may stand still).
  const a = await waitStats(page, (s) => s.robots.length === 3 && s.plotPoints > 10 && s.simTimeNs > 6.5e9, "three robots on the field and a plot, after the kick", 30000);
  await sleep(1500);
  const b = await stats(page);
  check(b.fieldTimeNs > a.fieldTimeNs, `the field did not redraw with newer samples (${a.fieldTimeNs} -> ${b.fieldTimeNs})`);
  const moved = b.robots.filter((r) => {
    const q = a.robots.find((x) => x.id === r.id);
    return q && Math.hypot(r.px - q.px, r.py - q.py) > 0.5;
  });
  check(moved.length >= 1, `no robot marker moved on the field in 1.5 s: ${JSON.stringify(a.robots)} -> ${JSON.stringify(b.robots)}`);
  check(b.plotPoints > a.plotPoints, `the plots did not grow (${a.plotPoints} -> ${b.plotPoints} points)`);
  check(b.mergedPoints > 0, "no det Sigma_merged sample plotted");
  console.log(`field: ${moved.length} robots moved; plots: ${a.plotPoints} -> ${b.plotPoints} points; ${b.fps.toFixed(0)} fps`);
  // The search phase (the ball lost at ~9.4 s): modes, the leader's path and the detours on view.
  await waitStats(page, (s) => s.simTimeNs >= 15e9, "simulated time 15 s", 30000);
  await screenshot(page, out, "page");

  // The inspector: the selected component's ports with their latest samples.
  await page.click('g.node[data-component="nmpfc_1"]');
  await page.waitForSelector("#inspector:not([hidden]) pre[data-topic='nmpfc_1.plan']", { timeout: 5000 });
  await page.waitForFunction(() => document.querySelector("#inspector pre[data-topic='nmpfc_1.plan']")?.textContent.includes("robot_id: 1"), null, { timeout: 5000 });
  const inspector = await page.textContent("#inspector");
  check(inspector.includes("nmpfc_1") && inspector.includes("nmpfc_1.cmd") && inspector.includes("plant.states"), `the inspector does not show nmpfc_1's ports:\n${inspector}`);
  if (drawn.source === "graph") check(inspector.includes("d_val"), "the inspector shows no parameters");
  await screenshot(page, out, "page_inspector");
  check(page.errors.length === 0, `page errors: ${page.errors.join("; ")}`);
});
