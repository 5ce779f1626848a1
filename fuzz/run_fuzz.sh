#!/usr/bin/env bash
# run_fuzz.sh SECONDS: runs every libFuzzer target of $FUZZ_BUILD (default build-fuzz) for SECONDS
# on its corpus ($FUZZ_BUILD/corpus/<entry>, seeded by fuzz_seeds, kept between runs) and the
# inputs kept under fuzz/regressions/<entry>/. What breaks a reader goes to fuzz/found/<entry>/.
# Prints one line per target (executions, per second, coverage, corpus) and exits 1 if any target
# found something.
set -uo pipefail
cd "$(dirname "$0")/.."
seconds=${1:?usage: run_fuzz.sh SECONDS}
build=${FUZZ_BUILD:-build-fuzz}
logs=$build/fuzz-logs
mkdir -p "$logs"
"$build/fuzz/fuzz_seeds" "$build/corpus" >/dev/null || exit 1
failed=0
for bin in "$build"/fuzz/fuzz_*; do
  entry=${bin##*/fuzz_}
  [[ $entry == seeds ]] && continue
  found=fuzz/found/$entry
  mkdir -p "$found"
  dirs=("$build/corpus/$entry")
  [[ -d fuzz/regressions/$entry ]] && dirs+=("fuzz/regressions/$entry")
  # -timeout: an input taking longer is a hang; -rss_limit_mb: one using more memory is a bug too.
  "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$found/" "${dirs[@]}" >"$logs/$entry.log" 2>&1
  status=$?
  done_line=$(grep -E '^#[0-9]+\s+DONE' "$logs/$entry.log" | tail -n 1)
  rate=$(grep -oE 'stat::average_exec_per_sec:\s*[0-9]+' "$logs/$entry.log" | grep -oE '[0-9]+$')
  if ((status != 0)); then
    failed=1
    echo "fuzz_$entry: FOUND A PROBLEM (exit $status); input in $found/, log $logs/$entry.log:"
    grep -E 'ERROR|SUMMARY|property broken|==[0-9]+==' "$logs/$entry.log" | head -n 8
  else
    echo "fuzz_$entry: ${seconds} s, ${rate:-?} exec/s, ${done_line:-no DONE line}"
  fi
done
exit $failed
