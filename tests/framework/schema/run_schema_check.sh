#!/usr/bin/env bash
# CTest entry: installs the pinned npm packages when missing, then checks every graph file of the
# repository (must validate) and the structurally bad test graphs (must be rejected).
set -euo pipefail
src=$1
here="$src/tests/framework/schema"
command -v node >/dev/null || { echo "node is not installed (Debian: nodejs)"; exit 1; }
if [ ! -d "$here/node_modules/ajv" ]; then
  (cd "$here" && npm ci --no-audit --no-fund --silent) || { echo "npm ci failed: is the npm registry reachable?"; exit 1; }
fi
mapfile -t good < <(cd "$src" && git ls-files 'graphs/*.yaml' 'tests/graphs/good/*.yaml' 'examples/*.yaml' 2>/dev/null | sed "s|^|$src/|")
[ ${#good[@]} -gt 0 ] || mapfile -t good < <(find "$src/graphs" "$src/tests/graphs/good" "$src/examples" -name '*.yaml')
bad=("$src/tests/graphs/bad/unknown_top_key.yaml" "$src/tests/graphs/bad/not_a_mapping.yaml"
     "$src/tests/graphs/bad/bad_connection_syntax.yaml" "$src/tests/graphs/bad/clock_bad_mode.yaml"
     "$src/tests/graphs/bad/clock_bad_step.yaml" "$src/tests/graphs/bad/bad_qos.yaml")
node "$here/check_schema.mjs" "$src/framework/graph/graph.schema.json" --good "${good[@]}" --bad "${bad[@]}"
