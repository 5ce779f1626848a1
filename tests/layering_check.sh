#!/usr/bin/env bash
# Enforces the include direction of README "Architecture":
#   framework/core        -> the standard library only
#   framework/*           -> never components/ or tests/
#   components/msgs       -> other messages and framework/core (world_reading.h reads parameters and inputs)
#   components/<family>/  -> its own family, components/msgs, framework/core; never another family
#                            (components/geometry, the shared algorithm library, is open to all)
#   algorithm files listed in components/<family>/ALGORITHM_FILES -> never framework/ or msgs
#                            (no family has that list yet: the algorithm libraries are kept off the
#                            framework by not linking cohort_core)
#   tools/                -> framework/ and components/ (the composition point), never tests/
#   Cyclone DDS headers (<dds/...>) -> only in framework/dds/
set -u
cd "${1:-.}" || exit 2
files=$(git ls-files 'framework/*.h' 'framework/*.cpp' 'components/*.h' 'components/*.cpp' 'tools/*.h' 'tools/*.cpp' 2>/dev/null)
[ -n "$files" ] || files=$(find framework components tools -name '*.h' -o -name '*.cpp')
algo=$(for f in components/*/ALGORITHM_FILES; do [ -f "$f" ] || continue; d=$(dirname "$f");
       sed -e '/^\s*$/d' -e "s|^|$d/|" "$f"; done)
# One pass: "file:include" for every quoted include, checked by awk against the rules.
# shellcheck disable=SC2086
grep -HoE '^\s*#\s*include\s*"[^"]+"' $files | sed -E 's/:\s*#\s*include\s*"/:/; s/"$//' |
  awk -v algo="$algo" '
    BEGIN { n = split(algo, a, "\n"); for (i = 1; i <= n; i++) is_algo[a[i]] = 1; bad = 0 }
    {
      split($0, p, ":"); f = p[1]; inc = p[2]; split(f, parts, "/"); fam = parts[2]
      msg = ""
      if (f ~ /^tools\//) { if (inc ~ /^tests\//) msg = "tools include tests: " inc }
      else if (f ~ /^framework\/core\//) { if (inc !~ /^framework\/core\//) msg = "core includes " inc }
      else if (f ~ /^framework\//) { if (inc ~ /^(components|tests)\//) msg = "framework includes " inc }
      else if (f ~ /^components\/msgs\//) { if (inc !~ /^components\/msgs\// && inc !~ /^framework\/core\//) msg = "messages include " inc }
      else if (f ~ /^components\//) {
        if (inc ~ /^tests\//) msg = "includes tests: " inc
        else if (inc ~ /^framework\// && inc !~ /^framework\/core\//) msg = "component includes " inc " (only framework/core is allowed)"
        else if (inc ~ /^components\// && inc !~ ("^components/(" fam "|msgs|geometry)/") && inc != "components/all_components.h") msg = "family " fam " includes another family: " inc
        if (msg == "" && (f in is_algo) && inc ~ /^(framework|components\/msgs)\//) msg = "algorithm file includes " inc
      }
      if (msg != "") { print "layering: " f ": " msg; bad = 1 }
    }
    END { exit bad }' || exit 1
# shellcheck disable=SC2086
dds=$(grep -lE '^\s*#\s*include\s*<dds/' $files | grep -v '^framework/dds/')
if [ -n "$dds" ]; then
  echo "layering: Cyclone DDS headers are included outside framework/dds:" $dds
  exit 1
fi
echo "layering: ok"
