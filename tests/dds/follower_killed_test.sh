#!/usr/bin/env bash
# Sim 1 on the wall clock, split into four processes (plant, robot_1..3) over Cyclone on loopback.
# robot_2 is killed with SIGKILL after KILL_AT s: its mates print it gone within the liveliness
# lease (measured from the kill); it is restarted after RESTART_AT s and its mates print it back;
# at the end robots 1 and 3 are within 1.2 +- 0.1 m of the ball (from the plant's recording), and
# robot 2, killed before it got there, reaches the formation after its restart.
#   follower_killed_test.sh COHORT REPO OUT
set -euo pipefail
COHORT=$1 REPO=$2 OUT=$3
source "$REPO/tests/dds/e2e_lib.sh"
trap stop_started EXIT
trap 'exit 1' INT TERM  # so that the EXIT trap runs on a signal too

DURATION=10 KILL_AT=1 RESTART_AT=5
LEASE_MS=500 MARGIN_MS=300  # the lease is checked on Cyclone's thread, the line comes at the next tick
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

expect_gone robot_2 "$kill_at" $((LEASE_MS + MARGIN_MS)) robot_1 robot_3

sleep_until "$t0" "$RESTART_AT"
restart_at=$EPOCHREALTIME
start robot_2b "$COHORT" run "$GRAPH" --process robot_2 --set clock.mode=wall \
  --duration "$DURATION" --domain "$DOMAIN" -q
expect_back robot_2 "$restart_at" robot_1 robot_3
finish_restarted robot_2b plant robot_1 robot_3
for mate in robot_1 robot_3; do
  grep -q 'dds: robot_2 was gone 1 time and came back 1 time' "$OUT/$mate.log" ||
    fail "$mate's summary does not count robot_2 gone once and back once: $(cat "$OUT/$mate.log")"
done

"$COHORT" metrics "$OUT/plant.mcap" --json >"$OUT/metrics.json"
expect_converged "$OUT/metrics.json" 1 3
# Killed before it reached the formation, robot 2 reaches it after its restart: its mates'
# cameras and the plant use it again. (The processes' clocks start together at their barrier.)
restart_run=$(awk -v r="$restart_at" -v o="${OFFSET[robot_1]}" 'BEGIN { printf "%.3f", r - o }')
converged=$(robot_metric "$OUT/metrics.json" 2 converged_at_s | awk '{ printf "%.3f", $1 }')
[[ -n $converged ]] || fail "robot 2 never reached the formation after its restart: $(cat "$OUT/metrics.json")"
awk -v c="$converged" -v r="$restart_run" 'BEGIN { exit !(c >= r) }' ||
  fail "robot 2 converged at t=$converged s, before its restart at t=$restart_run s: it was not killed in time"
expect_converged "$OUT/metrics.json" 2
note "robot 2 reached the formation at t=$converged s, after its restart at t=$restart_run s"
echo "PASS"
