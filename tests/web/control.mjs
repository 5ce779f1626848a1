// The run controls of the live page: Pause stops the field and the plots (nothing changes while
// paused), Step advances the run by the chosen ticks (then paused again), Resume runs on, and
// the rate reaches the run.
import { run, startCohort, openPage, stats, waitStats, screenshot, check, sleep } from "./lib.mjs";

const STEP_NS = 1e6; // graphs/demo.yaml: clock.step 0.001 s

function same(a, b) {
  return JSON.stringify([a.robots, a.plotPoints, a.fieldTimeNs, a.simTimeNs]) === JSON.stringify([b.robots, b.plotPoints, b.fieldTimeNs, b.simTimeNs]);
}

run("web_control", async ({ cohort, repo, web, out }) => {
  const c = await startCohort(cohort, ["run", "graphs/demo.yaml", "--live", "127.0.0.1:0", "--live-root", web, "--duration", "300"], repo);
  const page = await openPage(c.url);
  // After the kick at 6 s, when the robots are moving (a step must move them).
  await waitStats(page, (s) => s.connected && s.robots.length === 3 && s.plotPoints > 20 && s.simTimeNs > 6.5e9, "the run on the page, after the kick", 30000);

  await page.click("#pause");
  await page.waitForFunction(() => document.getElementById("run-state").dataset.state === "paused", null, { timeout: 5000 });
  check((await page.textContent("#pause")) === "Resume", "the pause button does not offer Resume when paused");
  await sleep(500); // what was sent before the pause has arrived
  const a = await stats(page);
  await sleep(2000);
  const b = await stats(page);
  check(same(a, b), `the page changed while paused:\n${JSON.stringify(a)}\n${JSON.stringify(b)}`);
  console.log(`paused at ${a.simTimeNs / 1e9} s: nothing changed in 2 s`);
  await screenshot(page, out, "control_paused");

  await page.selectOption("#ticks", "100");
  await page.click("#step");
  const c1 = await waitStats(page, (s) => s.simTimeNs >= a.simTimeNs + 100 * STEP_NS, "the step to arrive", 5000);
  await sleep(500);
  const c2 = await stats(page);
  check(c2.simTimeNs === a.simTimeNs + 100 * STEP_NS, `a step of 100 ticks went from ${a.simTimeNs} to ${c2.simTimeNs} ns`);
  check(c2.fieldTimeNs > a.fieldTimeNs, "the field did not advance with the step");
  check(c2.plotPoints > a.plotPoints, "the plots did not advance with the step");
  check(JSON.stringify(c2.robots) !== JSON.stringify(a.robots), "no robot moved in the step");
  check((await page.evaluate(() => document.getElementById("run-state").dataset.state)) === "paused", "the run is not paused after the step");
  await sleep(1500);
  check(same(c2, await stats(page)), "the page changed after the step while paused");
  console.log(`step: ${a.simTimeNs / 1e9} s -> ${c2.simTimeNs / 1e9} s, ${c2.plotPoints - a.plotPoints} plot points (${c1.simTimeNs === c2.simTimeNs ? "at once" : "in parts"})`);

  await page.selectOption("#rate", "0.5");
  await page.click("#pause");
  await page.waitForFunction(() => document.getElementById("run-state").dataset.state === "running", null, { timeout: 5000 });
  const d = await stats(page);
  const wall = Date.now();
  await sleep(2000);
  const e = await stats(page);
  const simS = (e.simTimeNs - d.simTimeNs) / 1e9;
  const wallS = (Date.now() - wall) / 1000;
  check(e.plotPoints > d.plotPoints && simS > 0, "the run did not go on after Resume");
  check(simS <= 0.5 * wallS + 0.3, `at rate 0.5 the run advanced ${simS} s in ${wallS} s of wall time`);
  console.log(`resumed at rate 0.5: ${simS.toFixed(2)} s simulated in ${wallS.toFixed(2)} s`);
  check(page.errors.length === 0, `page errors: ${page.errors.join("; ")}`);
});
