// Seeking a replay from the live page: `cohort replay REC --live` advertises `seek` and the
// graph channel's `replay` range; the page shows a timeline slider, and moving it puts the field
// at the sought time (the robots where the recording has them then), ahead and back (the plots
// then end at the sought time).
import { execFileSync } from "node:child_process";
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { run, startCohort, openPage, waitStats, screenshot, check } from "./lib.mjs";

const SEEK_S = 12; // ahead of where the page joins the replay
const BACK_S = 5; // then back

/** The robots' poses of plant.states at `t` [s] from `cohort export`'s CSV. */
function statesAt(csv, t) {
  const [head, ...rows] = readFileSync(csv, "utf8").trim().split("\n");
  const cols = head.split(",");
  const row = rows.map((r) => r.split(",").map(Number)).find((r) => Math.abs(r[0] - t) < 1e-9);
  check(row, `plant.states has no sample at ${t} s`);
  const robots = [];
  for (let i = 0; cols.includes(`robots.${i}.id`); i++) {
    const at = (k) => row[cols.indexOf(`robots.${i}.${k}`)];
    robots.push({ id: at("id"), x: at("pose.x"), y: at("pose.y") });
  }
  return robots;
}

run("web_seek", async ({ cohort, repo, web, out }) => {
  const help = execFileSync(cohort, ["replay", "--help"], { encoding: "utf8" });
  if (!help.includes("--live")) {
    console.log("web_seek: skipped: cohort replay has no --live yet");
    process.exit(0);
  }
  const rec = join(out, "seek_demo.mcap");
  execFileSync(cohort, ["run", "graphs/demo.yaml", "--duration", "20", "-q", "--record", rec], { cwd: repo });
  execFileSync(cohort, ["export", rec, "--format", "csv", "--out", join(out, "seek_csv")], { cwd: repo });
  const csv = join(out, "seek_csv", "plant.states.csv");
  const want = statesAt(csv, SEEK_S);

  const c = await startCohort(cohort, ["replay", rec, "--live", "127.0.0.1:0", "--live-root", web, "--rate", "1"], repo);
  const page = await openPage(c.url);
  await waitStats(page, (s) => s.connected && s.robots.length === want.length && s.layouts > 0, "the replay on the page", 40000);
  await page.waitForSelector("#seek-box:not([hidden])", { timeout: 10000 });
  await page.click("#pause");
  await page.waitForFunction(() => document.getElementById("run-state").dataset.state === "paused", null, { timeout: 5000 });
  // The plots refill from the samples after the seek: on a loaded machine they may still be
  // empty when the field has moved, so a seek also waits for them to show something.
  const seek = async (t, poses) => {
    await page.locator("#seek").fill(String(t * 1000));
    const s = await waitStats(
      page,
      (x) => Math.abs(x.fieldTimeNs - t * 1e9) < 1e6 && x.plotLastS !== null,
      `the field and the plots at ${t} s`,
      10000,
    );
    for (const w of poses) {
      const r = s.robots.find((x) => x.id === w.id);
      check(r && Math.abs(r.x - w.x) < 1e-9 && Math.abs(r.y - w.y) < 1e-9, `robot ${w.id} at ${JSON.stringify(r)}, the recording has ${JSON.stringify(w)} at ${t} s`);
    }
    return s;
  };
  await seek(SEEK_S, want);
  console.log(`seek to ${SEEK_S} s: the field shows the recorded poses`);
  await screenshot(page, out, "seek");
  const back = await seek(BACK_S, statesAt(csv, BACK_S));
  check(back.plotLastS !== null && back.plotLastS <= BACK_S + 1e-9, `after seeking back to ${BACK_S} s the plots still reach ${back.plotLastS} s`);
  console.log(`seek back to ${BACK_S} s: the field shows the recorded poses, the plots end there`);
  check(page.errors.length === 0, `page errors: ${page.errors.join("; ")}`);
});
