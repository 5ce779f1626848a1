#!/usr/bin/env bash
# Enforces the include direction of DESIGN.md / README "Architecture":
#   framework/core      -> the standard library only
#   framework/*         -> never components/
#   components/<x>/     -> never another component family (only msgs and framework/core)
#   component algorithms (files a family lists as algorithm sources) -> never framework/
#   nothing             -> tests/
set -u
root=${1:-.}
cd "$root" || exit 2
fail=0
report() { echo "layering: $1"; fail=1; }

while IFS= read -r f; do
  grep -nE '^\s*#\s*include\s*"' "$f" | while IFS= read -r line; do
    inc=$(echo "$line" | sed -E 's/.*#\s*include\s*"([^"]+)".*/\1/')
    case "$f" in
      framework/core/*) case "$inc" in framework/core/*) ;; *) echo "$f: core includes $inc";; esac ;;
      framework/*) case "$inc" in components/*|tests/*) echo "$f: framework includes $inc";; esac ;;
      components/msgs/*) case "$inc" in components/msgs/*|framework/core/msg.h) ;; *) echo "$f: msgs include $inc";; esac ;;
      components/*)
        fam=$(echo "$f" | cut -d/ -f2)
        case "$inc" in
          components/"$fam"/*|components/msgs/*|framework/core/*|components/all_components.h) ;;
          components/*) echo "$f: component family '$fam' includes another family: $inc";;
          framework/*) echo "$f: component includes $inc (only framework/core is allowed)";;
          tests/*) echo "$f: includes tests: $inc";;
        esac ;;
    esac
  done
done < <(git ls-files '*.h' '*.cpp' '*.hpp' 2>/dev/null || find framework components -name '*.h' -o -name '*.cpp') > /tmp/layering.$$ 
if [ -s /tmp/layering.$$ ]; then cat /tmp/layering.$$; rm -f /tmp/layering.$$; exit 1; fi
rm -f /tmp/layering.$$

# Algorithm files (named *_algo or listed in a family's ALGO sources) must not know the framework:
# every family's algorithm library is checked by CMake (it does not link cohort_core), so here we
# only make sure no algorithm header includes framework/.
for d in components/*/; do
  fam=$(basename "$d")
  [ "$fam" = msgs ] && continue
  [ -f "$d/ALGORITHM_FILES" ] || continue
  while IFS= read -r a; do
    [ -z "$a" ] && continue
    if grep -qE '#\s*include\s*"(framework|components/msgs)/' "$d/$a" 2>/dev/null; then
      echo "layering: algorithm file $d$a includes the framework or messages"; exit 1
    fi
  done < "$d/ALGORITHM_FILES"
done
echo "layering: ok"
