#!/usr/bin/env bash
# Ctrl-C during a run (SIGINT): the sources stop, what they recorded stays a complete log,
# results.json keeps what was processed and says "interrupted", and the command says so first
# (a node that then fails for want of the stopped session's data comes after it), exit status 130.
set -euo pipefail
grounded=$1 graph=$2 out=$3
rm -rf "$out" && mkdir -p "$out"
# Chapter 6 on one object: 5 trials, one per block; interrupted once the first is done.
"$grounded" run "$graph" --set 'objects=[red_bucket]' --threads 1 --out "$out/run" --record "$out/run.glog" --record-streams commands \
  2>"$out/stderr" >"$out/stdout" &
pid=$!
for _ in $(seq 3000); do  # up to 5 minutes: the sanitizer build simulates ~10x slower
  grep -q '^\[session\] trial 1/5' "$out/stderr" && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.1
done
grep -q '^\[session\] trial 1/5' "$out/stderr" || { echo "the first trial never ended:"; cat "$out/stderr"; exit 1; }
kill -INT "$pid"
status=0
wait "$pid" || status=$?
[ "$status" -eq 130 ] || { echo "exit status $status, expected 130:"; cat "$out/stderr"; exit 1; }
first=$(grep -v '^\[' "$out/stderr" | head -n 1)
[ "$first" = "interrupted: the sources were stopped early; results.json holds what was processed until then" ] ||
  { echo "the first message is not the interrupt:"; cat "$out/stderr"; exit 1; }
python3 - "$out/run/results.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert r.get("interrupted") is True, "results.json does not say interrupted"
assert r["provenance"]["sim_s"] > 0, "no simulated time kept"
PY
"$grounded" log info "$out/run.glog" | grep -qx 'status: complete' ||
  { echo "the record log is not complete:"; "$grounded" log info "$out/run.glog"; exit 1; }
