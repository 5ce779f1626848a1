#!/usr/bin/env bash
# Compiles tests/framework/param_decl_misuse.cpp once per case: case 0 must compile, every other
# case must fail with its expected error (so that it fails for the reason it stands for).
# usage: param_decl_misuse_check.sh CXX SOURCE_ROOT
set -u
export LC_ALL=C  # plain quotes in the compiler's messages
cxx=$1
root=$2
src=$root/tests/framework/param_decl_misuse.cpp
compile() { "$cxx" -std=c++17 -fsyntax-only -Wall -Wextra -Werror -I"$root" -DCASE="$1" "$src" 2>&1; }

if ! out=$(compile 0); then
  echo "case 0 (the right declarations) does not compile:"
  echo "$out"
  exit 1
fi
# case | what the error must mention (an extended regular expression)
expected=(
  "1|no matching (member )?function|too many arguments"
  "2|an integer parameter's default is an integer"
  "3|a flag's default is true or false"
  "4|a real parameter's default is a number"
  "5|cannot convert|cannot initialize"
  "6|nodiscard|ignoring return(ed)? value"
  "7|an integer parameter's range is integers"
  "8|no member named .unit."
)
bad=0
for e in "${expected[@]}"; do
  n=${e%%|*}
  want=${e#*|}
  if out=$(compile "$n"); then
    echo "case $n compiles but must not"
    bad=1
  elif ! grep -qE "$want" <<<"$out"; then
    echo "case $n fails, but not with /$want/:"
    echo "$out" | head -20
    bad=1
  fi
done
[ $bad -eq 0 ] && echo "param_decl_misuse: case 0 compiles, cases 1-${#expected[@]} fail as expected"
exit $bad
