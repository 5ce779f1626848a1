#!/usr/bin/env bash
# The team searching a field without a ball (tests/dds/graphs/search_empty_field.yaml, wall
# clock), split into four processes over Cyclone on loopback. robot_1 leads the search; it is
# killed with SIGKILL after KILL_AT s. Its mates print it gone, their mode switches elect robot 2
# within the liveliness lease plus t_leader of the kill (reason "leader silent", from their
# recordings) and robot 2's planner publishes search paths after it took over. robot_1 is
# restarted after RESTART_AT s: its mates print it back and hand the lead back to it ("leader
# back"), so it is heard and used again.
#   leader_killed_test.sh COHORT REPO OUT
set -euo pipefail
COHORT=$1 REPO=$2 OUT=$3
source "$REPO/tests/dds/e2e_lib.sh"
trap stop_started EXIT
trap 'exit 1' INT TERM  # so that the EXIT trap runs on a signal too

DURATION=12 KILL_AT=4 RESTART_AT=7
LEASE_MS=500 T_LEADER_MS=500
MARGIN_MS=300  # for the gone line: the lease is checked on Cyclone's thread, the line comes at the next tick
DOMAIN=$((1 + $$ % 230))
rm -rf "$OUT" && mkdir -p "$OUT"
GRAPH=$REPO/tests/dds/graphs/search_empty_field.yaml

for p in plant robot_1 robot_2 robot_3; do
  start "$p" "$COHORT" run "$GRAPH" --process "$p" --duration "$DURATION" --domain "$DOMAIN" \
    --record "$OUT/$p.mcap" -q
done
t0=$EPOCHREALTIME
sleep "$KILL_AT"
kill_hard robot_1
kill_at=$KILLED_AT
note "robot_1 (the leader) killed $(ms "$t0" "$kill_at") ms after the start"

expect_gone robot_1 "$kill_at" $((LEASE_MS + MARGIN_MS)) robot_2 robot_3

sleep_until "$t0" "$RESTART_AT"
restart_at=$EPOCHREALTIME
start robot_1b "$COHORT" run "$GRAPH" --process robot_1 --duration "$DURATION" \
  --domain "$DOMAIN" -q
expect_back robot_1 "$restart_at" robot_2 robot_3
finish_restarted robot_1b plant robot_2 robot_3

# switch_after CSV REASON LEADER FROM_S: the time [s, run clock] of the first switch at or after
# FROM_S with that reason and new leader, or nothing.
switch_after() {
  awk -F, -v reason="$2" -v leader="$3" -v from="$4" '
    NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
    { r = $col["reason"]; gsub(/"/, "", r) }
    r == reason && $col["leader_id"] == leader && $col["time"] + 0 >= from + 0 { printf "%.3f\n", $col["time"]; exit }' "$1"
}
for mate in robot_2 robot_3; do
  id=${mate#robot_}
  "$COHORT" export "$OUT/$mate.mcap" --format csv --out "$OUT/${mate}_csv" >/dev/null 2>&1
  switches=$OUT/${mate}_csv/mode_$id.switches.csv
  [[ -f $switches ]] || fail "no mode_$id.switches in $OUT/$mate.mcap"
  kill_run=$(awk -v k="$kill_at" -v o="${OFFSET[$mate]}" 'BEGIN { printf "%.6f", k - o }')
  took=$(switch_after "$switches" "leader silent" 2 "$kill_run")
  [[ -n $took ]] || fail "mode_$id never elected robot 2 after the kill (t=$kill_run s): $(cat "$switches")"
  took_ms=$(ms "$kill_run" "$took")
  note "mode_$id: robot 2 leads (leader silent) at t=$took s, ${took_ms} ms after the kill" \
    "(lease + t_leader = $((LEASE_MS + T_LEADER_MS)) ms)"
  ((took_ms <= LEASE_MS + T_LEADER_MS)) || fail "mode_$id took ${took_ms} ms to elect robot 2"
  restart_run=$(awk -v k="$restart_at" -v o="${OFFSET[$mate]}" 'BEGIN { printf "%.6f", k - o }')
  back=$(switch_after "$switches" "leader back" 1 "$restart_run")
  [[ -n $back ]] || fail "mode_$id never handed the lead back to the restarted robot 1: $(cat "$switches")"
  note "mode_$id: robot 1 leads again (leader back) at t=$back s, $(ms "$restart_run" "$back") ms after the restart"
  if [[ $mate == robot_2 ]]; then
    paths=$OUT/${mate}_csv/planner_2.path.csv
    n=$(awk -F, -v from="$took" 'NR > 1 && $1 + 0 >= from + 0' "$paths" | wc -l)
    ((n > 0)) || fail "planner_2 published no path after it took the lead at t=$took s"
    note "planner_2 published $n paths after it took the lead"
  fi
done
echo "PASS"
