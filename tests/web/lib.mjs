// Shared by the browser tests of the live page: start `cohort ... --live 127.0.0.1:0` and learn
// its URL, open the page in Debian's headless Chromium through playwright-core, read what the
// page publishes in window.cohortStats, parse `cohort graph`'s dot output. Every process started
// here is killed on every path.
import { spawn, execFileSync } from "node:child_process";
import { mkdirSync } from "node:fs";
import { join } from "node:path";
import { chromium } from "playwright-core";

export const CHROMIUM = "/usr/bin/chromium";

const children = new Set();
let browser = null;
export function killAll() {
  for (const c of children) if (c.exitCode === null && c.signalCode === null) c.kill("SIGKILL");
  children.clear();
}
process.on("exit", killAll);
for (const sig of ["SIGINT", "SIGTERM"]) process.on(sig, () => process.exit(130));

export function check(cond, message) {
  if (!cond) throw new Error(message);
}
export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/** Runs `main(ctx)`; prints PASS or the failure, closes the browser, exits 0 or 1. */
export async function run(name, main) {
  const [cohort, repo, web, out] = process.argv.slice(2);
  mkdirSync(out, { recursive: true });
  try {
    await main({ cohort, repo, web, out });
    console.log(`${name}: PASS`);
    await browser?.close();
    process.exit(0);
  } catch (e) {
    console.error(`${name}: FAIL: ${e.stack ?? e}`);
    await browser?.close().catch(() => {});
    process.exit(1);
  }
}

/** Starts `cohort ARGS` in `cwd`; resolves with the page URL once it printed its live URL. */
export async function startCohort(cohort, args, cwd) {
  const proc = spawn(cohort, args, { cwd, stdio: ["ignore", "ignore", "pipe"] });
  children.add(proc);
  let stderr = "";
  let url = null;
  proc.stderr.on("data", (d) => {
    stderr += d.toString();
    const m = /live:.*?(?:ws|http):\/\/([^\s/]+)/.exec(stderr);
    if (m && !url) url = `http://${m[1]}/`;
  });
  const start = Date.now();
  while (!url) {
    if (proc.exitCode !== null) throw new Error(`cohort exited (${proc.exitCode}) before serving:\n${stderr}`);
    if (Date.now() - start > 30000) throw new Error(`cohort printed no live URL:\n${stderr}`);
    await sleep(20);
  }
  return { proc, url, stderr: () => stderr };
}

/** Starts headless Chromium (before cohort, so that the page sees the run from its start). */
export async function startBrowser() {
  browser ??= await chromium.launch({ executablePath: CHROMIUM, args: ["--no-sandbox"] });
  return browser;
}

/** A page of the live server at `url` in headless Chromium; page errors fail the test. */
export async function openPage(url, { width = 1600, height = 1000 } = {}) {
  await startBrowser();
  const page = await browser.newPage({ viewport: { width, height } });
  const errors = [];
  page.on("pageerror", (e) => errors.push(e.message));
  // Chromium logs the page's reconnection attempts after the server went away; those are not
  // the page's errors.
  page.on("console", (m) => {
    if (m.type() === "error" && !/WebSocket connection to .* failed/.test(m.text())) errors.push(m.text());
  });
  page.errors = errors;
  await page.goto(url);
  return page;
}

/** window.cohortStats of `page`. */
export const stats = (page) => page.evaluate(() => window.cohortStats ?? null);

/** Polls `pred(stats)` every 100 ms until it holds; fails with `what` after timeoutMs. */
export async function waitStats(page, pred, what, timeoutMs = 20000) {
  const end = Date.now() + timeoutMs;
  for (;;) {
    const s = await stats(page);
    if (s && pred(s)) return s;
    if (Date.now() > end) throw new Error(`timed out waiting for ${what}; last stats: ${JSON.stringify(s)}`);
    check(page.errors.length === 0, `page errors: ${page.errors.join("; ")}`);
    await sleep(100);
  }
}

export async function screenshot(page, out, name) {
  const path = join(out, `${name}.png`);
  await page.screenshot({ path });
  console.log(`screenshot: ${path}`);
  return path;
}

/** The wired graph of `graph` from `cohort graph --dot`: {components: [name], connections: [{from, toComponent, toPort}]}. */
export function dotGraph(cohort, repo, graph) {
  const dot = execFileSync(cohort, ["graph", graph, "--dot"], { cwd: repo, encoding: "utf8" });
  const components = [...dot.matchAll(/^\s*"([^"]+)" \[label=/gm)].map((m) => m[1]);
  const connections = [...dot.matchAll(/^\s*"([^"]+)" -> "([^"]+)" \[label="([^"]+) -> ([^"]+)"/gm)].map((m) => ({
    from: `${m[1]}.${m[3]}`,
    toComponent: m[2],
    toPort: `${m[2]}.${m[4]}`,
  }));
  check(components.length > 0 && connections.length > 0, `cohort graph --dot gave no graph:\n${dot}`);
  return { components, connections };
}
