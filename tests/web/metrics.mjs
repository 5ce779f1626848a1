// The page's plots measure what `cohort metrics` measures: the last values of each robot's
// distance, facing error and inner product, and the last det Sigma_merged, as the page computed
// them from the live channels of a run, equal those of the same run recorded (same graph, same
// seed: the same samples).
import { execFileSync } from "node:child_process";
import { join } from "node:path";
import { run, startBrowser, startCohort, openPage, waitStats, check, sleep } from "./lib.mjs";

const DURATION = "8"; // the ball rolls after the kick at 6 s: the inner products are not zero
const close = (a, b) => (a === null || b === null ? a === b : Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(b)));

run("web_metrics", async ({ cohort, repo, web, out }) => {
  const rec = join(out, "metrics_demo.mcap");
  execFileSync(cohort, ["run", "graphs/demo.yaml", "--duration", DURATION, "-q", "--record", rec], { cwd: repo });
  const want = JSON.parse(execFileSync(cohort, ["metrics", rec, "--json"], { cwd: repo, encoding: "utf8" }));

  await startBrowser();
  const c = await startCohort(cohort, ["run", "graphs/demo.yaml", "--live", "127.0.0.1:0", "--live-root", web, "--duration", DURATION], repo);
  const page = await openPage(c.url);
  await waitStats(page, (s) => s.connected, "the page to connect", 20000);
  const s = await waitStats(page, (x) => !x.connected && x.fieldTimeNs >= Number(DURATION) * 1e9 - 1e7, "the run to end", 60000);
  await sleep(500);
  const got = await waitStats(page, (x) => x.frames > s.frames + 20, "the last frames measured");
  for (const r of want.robots) {
    const f = got.finals[r.id];
    check(f, `the page has no series of robot ${r.id}`);
    check(close(f.distance, r.final_distance_m), `robot ${r.id}: final distance ${f.distance} on the page, ${r.final_distance_m} by cohort metrics`);
    check(close(f.facing, r.final_facing_error_deg), `robot ${r.id}: final facing error ${f.facing} deg on the page, ${r.final_facing_error_deg} by cohort metrics`);
    check(close(f.inner, r.final_inner_product), `robot ${r.id}: final inner product ${f.inner} on the page, ${r.final_inner_product} by cohort metrics`);
  }
  check(close(got.mergedLast, want.det_sigma_merged_last), `final det Sigma_merged ${got.mergedLast} on the page, ${want.det_sigma_merged_last} by cohort metrics`);
  console.log(`final values of ${want.robots.length} robots and det Sigma_merged equal cohort metrics' (run of ${DURATION} s)`);
  check(page.errors.length === 0, `page errors: ${page.errors.join("; ")}`);
});
