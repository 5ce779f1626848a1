# Helpers of the DDS end-to-end drivers (sourced by bash scripts; bash 5 for EPOCHREALTIME).
# Each process started here writes its stderr and stdout to OUT/<name>.log, every line prefixed
# with the wall time it arrived at ("1765983000.123456 dds: robot_2 gone ..."), so that a driver
# measures from a kill to a line without trusting either process's own clock.

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

note() { echo "-- $*" >&2; }

# Prefixes each line read with the wall time it arrived at.
stamp_lines() {
  local line
  while IFS= read -r line; do printf '%s %s\n' "$EPOCHREALTIME" "$line"; done
}

# start NAME CMD...: runs CMD in the background, its output stamped into OUT/NAME.log; sets
# PID_<NAME> to its process id (the command's own, so that kill reaches it and not the stamper).
start() {
  local name=$1
  shift
  "$@" > >(stamp_lines >>"$OUT/$name.log") 2>&1 &
  printf -v "PID_$name" '%s' "$!"
  STARTED+=("$!")
}

# kill_hard NAME: SIGKILL of process NAME; sets KILLED_AT to the wall time of the kill.
kill_hard() {
  local pid_var="PID_$1"
  kill -KILL "${!pid_var}"
  KILLED_AT=$EPOCHREALTIME
  wait "${!pid_var}" 2>/dev/null || true  # reaped here, so bash does not report it
}

# sleep_until T0 S: sleeps until S seconds after wall time T0 (at once if that has passed).
sleep_until() {
  sleep "$(awk -v t0="$1" -v now="$EPOCHREALTIME" -v s="$2" 'BEGIN { d = s - (now - t0); print (d > 0 ? d : 0) }')"
}

# wait_for FILE REGEX SECONDS: waits until a line of FILE matches REGEX; prints that line (with its
# arrival stamp). Fails after SECONDS.
wait_for() {
  local file=$1 regex=$2 limit=$3 line
  local end=$((SECONDS + limit))
  while ((SECONDS < end)); do
    line=$(grep -E -m1 -- "$regex" "$file" 2>/dev/null) && {
      printf '%s\n' "$line"
      return 0
    }
    sleep 0.05
  done
  fail "no line matching '$regex' in $file within ${limit} s; it has:
$(tail -n 20 "$file" 2>/dev/null)"
}

# wait_end NAME SECONDS: waits for process NAME to exit (fails after SECONDS); returns its status.
wait_end() {
  local pid_var="PID_$1" limit=$2
  local end=$((SECONDS + limit))
  while kill -0 "${!pid_var}" 2>/dev/null; do
    ((SECONDS < end)) || fail "$1 still runs after ${limit} s"
    sleep 0.1
  done
  wait "${!pid_var}"
}

# Kills every process started here that still runs (the EXIT trap of a driver calls it).
stop_started() {
  local pid
  for pid in "${STARTED[@]}"; do kill -KILL "$pid" 2>/dev/null || true; done
}

# ms FROM TO: TO - FROM in whole milliseconds (wall times in seconds with decimals).
ms() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%d", (b - a) * 1000 + 0.5 }'; }

# run_clock_offset LINE: wall time minus the run time of a stamped line that says "at t=S s",
# i.e. the wall time at which that process's run clock read 0.
run_clock_offset() {
  awk '{ for (i = 1; i <= NF; ++i) if ($i ~ /^t=/) { sub(/^t=/, "", $i); printf "%.6f", $1 - $i; exit } }' <<<"$1"
}

# csv_column FILE NAME: prints column NAME of a CSV file written by `cohort export`, header excluded.
csv_column() {
  awk -F, -v name="$2" 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == name) c = i; next } c { print $c }' "$1"
}

# robot_metric METRICS_JSON ID FIELD: a number of robot ID in `cohort metrics --json` output
# ("final_distance_m", "converged_at_s"); nothing when it is missing or null.
robot_metric() {
  awk -v id="$2" -v field="$3" '
    { s = s $0 } END {
      n = split(s, parts, "\"id\": *")
      for (i = 2; i <= n; ++i) if (parts[i] + 0 == id && match(parts[i], "\"" field "\": *[-0-9.e]+")) {
        v = substr(parts[i], RSTART, RLENGTH); sub(/.*: */, "", v); print v; exit
      }
    }' "$1"
}

# expect_converged METRICS_JSON ID...: each robot ends within 1.2 +- 0.1 m of its target.
expect_converged() {
  local json=$1 id d
  shift
  for id in "$@"; do
    d=$(robot_metric "$json" "$id" final_distance_m)
    [[ -n $d ]] || fail "no final distance of robot $id in $(cat "$json")"
    awk -v d="$d" 'BEGIN { exit !(d >= 1.1 && d <= 1.3) }' || fail "robot $id ends ${d} m from the ball (1.2 +- 0.1)"
    note "robot $id ends ${d} m from the ball"
  done
}

# expect_gone VICTIM KILL_AT LIMIT_MS MATE...: each mate prints VICTIM gone (its liveliness lost)
# within LIMIT_MS of the wall time KILL_AT; sets OFFSET[mate] to the wall time at which that mate's
# run clock read 0.
declare -A OFFSET
expect_gone() {
  local victim=$1 kill_at=$2 limit=$3 mate line gone_ms
  shift 3
  for mate in "$@"; do
    line=$(wait_for "$OUT/$mate.log" "dds: $victim gone \\(liveliness lost on cohort/" 5)
    OFFSET[$mate]=$(run_clock_offset "$line")
    gone_ms=$(ms "$kill_at" "${line%% *}")
    note "$mate: '${line#* }' ${gone_ms} ms after the kill (limit ${limit} ms)"
    ((gone_ms <= limit)) || fail "$mate saw $victim gone ${gone_ms} ms after the kill"
  done
}

# expect_back VICTIM RESTART_AT MATE...: each mate prints VICTIM back (alive again) within 10 s.
expect_back() {
  local victim=$1 restart_at=$2 mate line
  shift 2
  for mate in "$@"; do
    line=$(wait_for "$OUT/$mate.log" "dds: $victim back \\(alive on cohort/" 10)
    note "$mate: '${line#* }' $(ms "$restart_at" "${line%% *}") ms after the restart"
  done
}

# finish_restarted NAME SURVIVOR...: waits for the survivors to end cleanly, then stops NAME, a
# restarted process: it runs the team's graph and duration (its peers check the run hash), so it
# would end as long after them as it started later. It must end cleanly too.
finish_restarted() {
  local restarted=$1 p
  shift
  for p in "$@"; do
    wait_end "$p" 30 || fail "$p failed: $(tail -n 5 "$OUT/$p.log")"
  done
  local pid_var="PID_$restarted"
  kill -TERM "${!pid_var}"
  wait_end "$restarted" 30 || fail "the restarted $restarted failed: $(tail -n 5 "$OUT/$restarted.log")"
}

STARTED=()
