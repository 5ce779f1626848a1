#!/usr/bin/env bash
# Sim 1 on the wall clock, split into four processes (plant, robot_1..3) over Cyclone on loopback.
# robot_2 is killed with SIGKILL after KILL_AT s: its mates print it gone within the liveliness
# lease (measured from the kill); it is restarted after RESTART_AT s and its mates print it back;
# at the end robots 1 and 3 are within 1.2 +- 0.1 m of the ball (from the plant's recording).
#   follower_killed_test.sh COHORT REPO OUT
set -euo pipefail
COHORT=$1 REPO=$2 OUT=$3
source "$REPO/tests/dds/e2e_lib.sh"
trap stop_started EXIT

DURATION=10 KILL_AT=2 RESTART_AT=5
LEASE_MS=500 MARGIN_MS=500  # a busy 2-core machine: the line comes at the mate's next tick
DOMAIN=$((1 + $$ % 230))
rm -rf "$OUT" && mkdir -p "$OUT"
GRAPH=$REPO/graphs/paper/sim1_convergence.yaml

process() {  # process NAME LOG: one process of the split Sim 1, recording its topics
  start "$2" "$COHORT" run "$GRAPH" --process "$1" --set clock.mode=wall --duration "$DURATION" \
    --domain "$DOMAIN" --record "$OUT/$2.mcap" -q
}
for p in plant robot_1 robot_2 robot_3; do process "$p" "$p"; done
t0=$EPOCHREALTIME
sleep "$KILL_AT"
kill_hard robot_2
kill_at=$KILLED_AT
note "robot_2 killed $(ms "$t0" "$kill_at") ms after the start"

for mate in robot_1 robot_3; do
  line=$(wait_for "$OUT/$mate.log" 'dds: robot_2 gone \(liveliness lost on cohort/' 5)
  gone_ms=$(ms "$kill_at" "${line%% *}")
  note "$mate: '${line#* }' ${gone_ms} ms after the kill (lease ${LEASE_MS} ms)"
  ((gone_ms <= LEASE_MS + MARGIN_MS)) || fail "$mate saw robot_2 gone ${gone_ms} ms after the kill"
done

sleep_until "$t0" "$RESTART_AT"
restart_at=$EPOCHREALTIME
start robot_2b "$COHORT" run "$GRAPH" --process robot_2 --set clock.mode=wall \
  --duration "$((DURATION - RESTART_AT))" --domain "$DOMAIN" -q
for mate in robot_1 robot_3; do
  line=$(wait_for "$OUT/$mate.log" 'dds: robot_2 back \(alive on cohort/' 10)
  note "$mate: '${line#* }' $(ms "$restart_at" "${line%% *}") ms after the restart"
done

for p in plant robot_1 robot_3 robot_2b; do
  wait_end "$p" 30 || fail "$p failed: $(tail -n 5 "$OUT/$p.log")"
done
for mate in robot_1 robot_3; do
  grep -q 'dds: robot_2 was gone 1 time and came back 1 time' "$OUT/$mate.log" ||
    fail "$mate's summary does not count robot_2 gone once and back once: $(cat "$OUT/$mate.log")"
done

"$COHORT" metrics "$OUT/plant.mcap" --json >"$OUT/metrics.json"
expect_converged "$OUT/metrics.json" 1 3
echo "PASS"
