#!/usr/bin/env bash
# Every C++ file of the repository is formatted with the repository's .clang-format.
set -u
cd "${1:-.}" || exit 2
command -v clang-format >/dev/null || { echo "format: clang-format is not installed (Debian: clang-format)"; exit 1; }
bad=$(git ls-files '*.h' '*.cpp' '*.hpp' | xargs -r -n 50 clang-format --dry-run 2>&1 | grep -oE '^[^:]+\.(h|cpp|hpp)' | sort -u)
if [ -n "$bad" ]; then
  echo "format: not formatted (run 'make format'):"
  echo "$bad"
  exit 1
fi
echo "format: ok"
