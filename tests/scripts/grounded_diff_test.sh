#!/usr/bin/env bash
# `grounded diff A B` as a test of a graph uses it (docs/testing.md): runs on one and two threads,
# and a replay of a recorded run, are the same results (exit 0); a changed value is named by its
# path (exit 1), within --rel/--abs it is not; what is not a run is an error naming it (exit 2).
set -euo pipefail
grounded=$1 graph=$2 out=$3
rm -rf "$out" && mkdir -p "$out"
cd "$out"

expect() {  # expect STATUS OUTPUT_FILE LINE: the last command's status and a whole line of its output
  [ "$status" -eq "$1" ] || { echo "exit status $status, expected $1:"; cat "$2"; exit 1; }
  grep -Fxq -- "$3" "$2" || { echo "expected the line '$3' in:"; cat "$2"; exit 1; }
}

"$grounded" run "$graph" --threads 1 --out one --record one.grlog --quiet >/dev/null
"$grounded" run "$graph" --threads 2 --out two --quiet >/dev/null
"$grounded" replay one.grlog --graph "$graph" --out replayed --quiet >/dev/null

status=0; "$grounded" diff one two >stdout || status=$?
expect 0 stdout "one and two: the same results (provenance not compared)"
status=0; "$grounded" diff one/results.json replayed >stdout || status=$?
expect 0 stdout "one/results.json and replayed: the same results (provenance not compared)"

# One label and one float changed in a copy of the first run.
mkdir changed
python3 - one/results.json changed/results.json <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
r["results"]["labels"]["labels"][4] += 1
r["results"]["xmeans"]["bic"] *= 1 + 1e-12
r["provenance"]["wall_s"] = 1e6  # never compared
json.dump(r, open(sys.argv[2], "w"), indent=2)
PY
label=$(python3 -c 'import json; print(json.load(open("one/results.json"))["results"]["labels"]["labels"][4])')
status=0; "$grounded" diff one changed >stdout || status=$?
expect 1 stdout "results.labels.labels[4]: $label vs $((label + 1))"
expect 1 stdout "one and changed: 2 differences (provenance not compared)"
grep -q '^results.xmeans.bic: ' stdout || { echo "the changed BIC is not named:"; cat stdout; exit 1; }
# A relative tolerance lets the float's last digits go, never the whole number.
status=0; "$grounded" diff one changed --rel 1e-9 >stdout || status=$?
expect 1 stdout "one and changed: 1 difference (provenance not compared)"
status=0; "$grounded" diff one changed --rel 1e-15 >stdout || status=$?
grep -q '^results.xmeans.bic: .* (beyond the tolerance)$' stdout || { echo "no tolerance note:"; cat stdout; exit 1; }
# --max shows the first differences and says there are more.
status=0; "$grounded" diff one changed --max 1 >stdout || status=$?
expect 1 stdout "... and more (--max 1 shown)"
expect 1 stdout "one and changed: more than 1 difference (provenance not compared)"

# --only compares the parts named alone; a part neither run has is an error, not "the same".
status=0; "$grounded" diff one changed --only results.xmeans >stdout || status=$?
expect 1 stdout "one and changed, only results.xmeans: 1 difference (provenance not compared)"
status=0; "$grounded" diff one changed --only 'results.labels.labels[3]' >stdout || status=$?
expect 0 stdout "one and changed, only results.labels.labels[3]: the same results (provenance not compared)"
status=0; "$grounded" diff one changed --only results.xmeans.nope >stdout 2>stderr || status=$?
expect 2 stderr "command line: error: --only 'results.xmeans.nope': neither run has it"
status=0; "$grounded" diff one changed --only 'results..x' >stdout 2>stderr || status=$?
expect 2 stderr "command line: error: --only 'results..x' is not a path such as summary.unified or x[\"a/b\"][0]"

# Not runs: exit 2, naming the file.
status=0; "$grounded" diff one missing >stdout 2>stderr || status=$?
expect 2 stderr "missing: error: cannot read it (a run folder or its results.json)"
echo '{"a": 1}' >not_a_run.json
status=0; "$grounded" diff not_a_run.json one >stdout 2>stderr || status=$?
expect 2 stderr "not_a_run.json: error: not a run's results (no \"results\" object at the top)"
status=0; "$grounded" diff one two --rel -1 >stdout 2>stderr || status=$?
expect 105 stderr "--rel: expected a number of 0 or more"
echo "grounded diff ok"
