// The live page's frame rate in headless Chromium while `cohort run graphs/demo.yaml --live`
// runs at real time (rate 1): frames per second from the page's requestAnimationFrame
// timestamps, how often the field and the plots were redrawn, and the page's own work per frame.
//   node web_fps.mjs COHORT REPO WEB [--seconds S] [--size WxH] [--check]   (WEB_FPS_VERBOSE=1: each second)
// Budget: at least 30 frames/s, the field and the plots each redrawn at least 30 times a second
// (each redraws in a frame that brought new samples); --check exits 1 below it. The slowest
// second is shown too: on a machine shared with builds it is where the scheduler took the CPU.
import { spawn } from "node:child_process";
import { chromium } from "playwright-core";

const BUDGET_FPS = 30;
const WARMUP_MS = 5000;
const [cohort, repo, web] = process.argv.slice(2);
const opt = (name, def) => {
  const i = process.argv.indexOf(name);
  return i > 0 ? process.argv[i + 1] : def;
};
const seconds = Number(opt("--seconds", "20"));
const [width, height] = opt("--size", "1600x1000").split("x").map(Number);
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

const proc = spawn(cohort, ["run", "graphs/demo.yaml", "--live", "127.0.0.1:0", "--live-root", web, "--rate", "1", "--duration", String(seconds + 30)], { cwd: repo, stdio: ["ignore", "ignore", "pipe"] });
process.on("exit", () => proc.kill("SIGKILL"));
let err = "";
const url = await new Promise((resolve, reject) => {
  proc.stderr.on("data", (d) => {
    err += d;
    const m = /live:.*?(?:ws|http):\/\/([^\s/]+)/.exec(err);
    if (m) resolve(`http://${m[1]}/`);
  });
  proc.on("exit", (c) => reject(new Error(`cohort exited (${c}):\n${err}`)));
});

const browser = await chromium.launch({ executablePath: "/usr/bin/chromium", args: ["--no-sandbox"] });
const page = await browser.newPage({ viewport: { width, height } });
await page.goto(url);
await sleep(WARMUP_MS);
const read = () => page.evaluate(() => ({ ...window.cohortStats, robots: undefined, wall: performance.now() }));
const samples = [await read()];
for (let i = 0; i < seconds; i++) {
  await sleep(1000);
  samples.push(await read());
}
await browser.close();

const rate = (key, a, b) => ((b[key] - a[key]) * 1000) / (b.frameTs - a.frameTs);
const first = samples[0];
const last = samples[samples.length - 1];
const perSecond = samples.slice(1).map((s, i) => rate("frames", samples[i], s));
const fps = rate("frames", first, last);
const minFps = Math.min(...perSecond);
if (process.env.WEB_FPS_VERBOSE) console.log(`frames/s, second by second: ${perSecond.map((f) => f.toFixed(0)).join(" ")}`);
const field = rate("fieldDraws", first, last);
const plots = rate("plotDraws", first, last);
const work = samples.slice(1).reduce((a, s) => a + s.workMs, 0) / (samples.length - 1);
const parts = Object.entries(last.parts ?? {}).map(([k, v]) => `${k} ${v.toFixed(2)}`).join(", ");
const decode = ((last.decodeMs - first.decodeMs) * 1000) / (last.wall - first.wall);
const ok = fps >= BUDGET_FPS && Math.min(field, plots) >= BUDGET_FPS;
console.log(
  `web_fps: ${fps.toFixed(1)} frames/s (slowest second ${minFps.toFixed(1)}), field redrawn ${field.toFixed(1)}/s, ` +
    `plots ${plots.toFixed(1)}/s, page work ${work.toFixed(2)} ms/frame, over ${seconds} s of graphs/demo.yaml at rate 1 ` +
    `in ${width}x${height} (simulated ${(first.simTimeNs / 1e9).toFixed(1)}-${(last.simTimeNs / 1e9).toFixed(1)} s); ` +
    `budget >= ${BUDGET_FPS}: ${ok ? "met" : "NOT met"}\n` +
    `  per frame [ms]: ${parts}; taking messages in: ${decode.toFixed(1)} ms per second`
);
process.exit(process.argv.includes("--check") && !ok ? 1 : 0);
