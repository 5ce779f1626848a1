#!/usr/bin/env bash
# CTest entry: installs cohort into a temporary prefix, builds examples/out_of_tree and the bad
# libraries of fixtures/ against it as separate CMake projects, runs the example's unit test, runs
# its graph with the installed `cohort` (listing, validation, recording, rerun, replay, IDL) and
# checks that each library `cohort` must refuse is refused with its file named and exit status 2.
set -euo pipefail
# Matches are checked with `grep PATTERN >/dev/null`, not `grep -q`: grep -q stops reading at the
# first match, and a cohort still writing then dies of SIGPIPE, which pipefail reports as failure.
src=$1 build=$2 cmake=$3 cxx=$4
tmp=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$tmp"' EXIT
fail() { echo "out_of_tree: FAIL: $*" >&2; exit 1; }

"$cmake" --install "$build" --prefix "$tmp/prefix" >/dev/null
cohort=$tmp/prefix/bin/cohort
[ -x "$cohort" ] || fail "cmake --install did not install bin/cohort"

# Like the Makefile: Ninja and ccache when present.
configure_args=(-DCMAKE_PREFIX_PATH="$tmp/prefix" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx")
command -v ninja >/dev/null && configure_args+=(-G Ninja)
command -v ccache >/dev/null && configure_args+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
export CCACHE_BASEDIR=$tmp
for p in example:"$src/examples/out_of_tree" fixtures:"$src/tests/out_of_tree/fixtures"; do
  name=${p%%:*} dir=${p#*:}
  "$cmake" -S "$dir" -B "$tmp/$name" "${configure_args[@]}" >"$tmp/$name.log" 2>&1 ||
    { cat "$tmp/$name.log"; fail "configuring $dir against the installation"; }
  "$cmake" --build "$tmp/$name" -j 2 >>"$tmp/$name.log" 2>&1 || { cat "$tmp/$name.log"; fail "building $dir"; }
done
"$tmp/example/ball_speed_test" --gtest_brief=1 || fail "the example's unit test"

# The example's graph and `--plugin ball_monitor`: the library found through COHORT_PLUGIN_PATH.
graph=$src/examples/out_of_tree/graphs/kicked_ball.yaml
export COHORT_PLUGIN_PATH=$tmp/nowhere:$tmp/example
"$cohort" components --plugin ball_monitor | grep '^ *ball_speed' >/dev/null || fail "cohort components does not list ball_speed"
"$cohort" components --plugin ball_monitor ball_speed | grep 'speed *ball_monitor::BallSpeed' >/dev/null ||
  fail "cohort components ball_speed does not show its output type"
"$cohort" check "$graph" >/dev/null || fail "cohort check $graph"
"$cohort" idl --plugin ball_monitor | grep 'struct BallSpeed' >/dev/null || fail "cohort idl lacks BallSpeed"
"$cohort" run "$graph" -q --record "$tmp/run.mcap" >"$tmp/run.log" 2>&1 || { cat "$tmp/run.log"; fail "cohort run"; }
grep -q 'ball faster than the limit' "$tmp/run.log" || { cat "$tmp/run.log"; fail "the kick was not flagged"; }
"$cohort" info "$tmp/run.mcap" | grep 'ball_speed.speed.*ball_monitor::BallSpeed' >/dev/null ||
  fail "the recording has no ball_speed.speed channel"
"$cohort" rerun "$tmp/run.mcap" --components ball_speed | grep identical >/dev/null || fail "cohort rerun differs"
# export decodes the library's own message when given the library, and says how when not.
"$cohort" export "$tmp/run.mcap" --plugin ball_monitor --out "$tmp/csv" >/dev/null 2>&1 || fail "cohort export --plugin"
head -n 1 "$tmp/csv/ball_speed.speed.csv" | grep '^log_time_s,raw,filtered,over_limit$' >/dev/null ||
  fail "export did not decode ball_monitor::BallSpeed: $(head -n 1 "$tmp/csv/ball_speed.speed.csv")"
raw=$("$cohort" export "$tmp/run.mcap" --out "$tmp/csv_raw" 2>&1) || fail "cohort export without the library"
grep -q "ball_speed.speed.*given with --plugin" <<<"$raw" || fail "export without the library does not say to give it: $raw"
cat >"$tmp/replay.yaml" <<YAML
plugins: [ball_monitor]
external: [plant.ball]
components:
  - {name: ball_speed, type: ball_speed, params: {time_constant: 0.1, limit: 3.0}}
connections:
  - {from: plant.ball, to: ball_speed.ball}
YAML
"$cohort" replay "$tmp/run.mcap" --graph "$tmp/replay.yaml" --rate 0 --record "$tmp/replay.mcap" >"$tmp/replay.log" 2>&1 ||
  fail "cohort replay --graph"
"$cohort" info "$tmp/replay.mcap" | grep 'ball_speed.speed' >/dev/null || fail "the replay recorded no ball_speed.speed"

# --plugin PATH and a graph's relative path, without the search path.
unset COHORT_PLUGIN_PATH
lib=$tmp/example/libball_monitor.so
"$cohort" components --plugin "$lib" ball_speed >/dev/null || fail "--plugin $lib"
mkdir -p "$tmp/g"
# A library named by --plugin is recorded; rerun loads it again without being told.
sed 's|plugins: \[ball_monitor\]||' "$graph" >"$tmp/g/unnamed.yaml"
"$cohort" run "$tmp/g/unnamed.yaml" --plugin "$lib" -q --record "$tmp/named.mcap" >/dev/null 2>&1 ||
  fail "cohort run --plugin $lib"
"$cohort" rerun "$tmp/named.mcap" --components ball_speed | grep identical >/dev/null ||
  fail "cohort rerun of a run with --plugin"
sed 's|plugins: \[ball_monitor\]|plugins: [../example/libball_monitor.so]|' "$graph" >"$tmp/g/relative.yaml"
"$cohort" check "$tmp/g/relative.yaml" >/dev/null || fail "a plugins: path relative to the graph file"

# Refusals: each names the file and exits 2. expect_refusal WHAT PATTERN -- COMMAND...
expect_refusal() {
  local what=$1 pattern=$2
  shift 3
  set +e
  "$@" >"$tmp/out.log" 2>&1
  local rc=$?
  set -e
  [ $rc -eq 2 ] || { cat "$tmp/out.log"; fail "$what: exit status $rc, expected 2"; }
  grep -qE -- "$pattern" "$tmp/out.log" || { cat "$tmp/out.log"; fail "$what: no '$pattern' in the message"; }
}
f=$tmp/fixtures
expect_refusal "a missing library" "$tmp/missing.so.*no such component library" -- \
  "$cohort" components --plugin "$tmp/missing.so"
expect_refusal "a library that does not load" "$tmp/run.mcap: cannot load component library: .*" -- \
  "$cohort" check "$graph" --plugin "$tmp/run.mcap"
expect_refusal "a library without the entry point" "libno_entry.so: .*cohort_plugin_register" -- \
  "$cohort" run "$graph" --plugin "$f/libno_entry.so"
expect_refusal "another cohort version" "libother_version.so: built against another cohort \(cohort 0.0.1" -- \
  "$cohort" idl --plugin "$f/libother_version.so"
expect_refusal "a built-in component type" "libbuiltin_type.so: component type 'gain' exists already" -- \
  "$cohort" components --plugin "$f/libbuiltin_type.so"
expect_refusal "a built-in message name" "libclashing_message.so: message type 'cohort::msgs::Scalar' exists already" -- \
  "$cohort" components --plugin "$f/libclashing_message.so"
cp "$lib" "$tmp/libball_monitor_copy.so"
expect_refusal "a type registered twice" "libball_monitor_copy.so: component type 'ball_speed' exists already" -- \
  "$cohort" components --plugin "$lib" --plugin "$tmp/libball_monitor_copy.so"
sed 's|plugins: \[ball_monitor\]|plugins: [./missing.so]|' "$graph" >"$tmp/g/missing.yaml"
expect_refusal "a graph's missing library" "missing.yaml:[0-9]+:[0-9]+: error: .*missing.so: no such component library" -- \
  "$cohort" check "$tmp/g/missing.yaml"
expect_refusal "a bare name off the search path" "kicked_ball.yaml:[0-9]+:[0-9]+: error: component library 'ball_monitor' not found" -- \
  "$cohort" run "$graph"
echo "out_of_tree: ok"
