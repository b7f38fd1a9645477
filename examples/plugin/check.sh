#!/usr/bin/env bash
# Installs grounded from BUILD into a prefix, builds this plugin against it
# with find_package(grounded), runs a graph that uses the plugin's node, and
# runs the plugin project's own test (its results against expected/).
# Usage: check.sh BUILD_DIR WORK_DIR
set -euo pipefail
build="$1"
mkdir -p "$2"
work="$(cd "$2" && pwd)"
here="$(cd "$(dirname "$0")" && pwd)"
rm -rf "$work"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$here" -B "$work/build" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/build" >/dev/null
# To a file first: `grep -q` in a pipe exits at the first match and, under pipefail, the listing's
# SIGPIPE would fail the check once the node list outgrows the pipe's buffer.
"$work/prefix/bin/grounded" nodes --plugin "$work/build/libscale_nodes.so" > "$work/nodes.txt"
grep -q '^example.Scale ' "$work/nodes.txt"
"$work/prefix/bin/grounded" run --plugin "$work/build/libscale_nodes.so" "$here/scale.yaml" --out "$work/run" >/dev/null
python3 - "$work/run/results.json" "$here/../../graphs/data/three_blobs.csv" <<'PY'
import csv, json, sys
scaled = json.load(open(sys.argv[1]))["results"]["scaled"]["values"]
rows = [[float(v) for v in r[1:]] for r in list(csv.reader(open(sys.argv[2])))[1:]]
assert len(scaled) == len(rows) == 150, (len(scaled), len(rows))
for got, src in zip(scaled, rows):
    assert all(abs(g - 10 * s) < 1e-9 for g, s in zip(got, src)), (got, src)
print("plugin example ok: 150 rows scaled by 10")
PY
ctest --test-dir "$work/build" --output-on-failure >"$work/ctest.txt" ||
  { cat "$work/ctest.txt"; exit 1; }
grep -q '100% tests passed, 0 tests failed out of 2' "$work/ctest.txt" || { cat "$work/ctest.txt"; exit 1; }
