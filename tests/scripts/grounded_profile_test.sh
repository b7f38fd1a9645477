#!/usr/bin/env bash
# `grounded run --profile` prints the run's profile on stderr; `grounded profile` prints it for a
# finished run, given its folder or its results.json, and exits 2 for something else.
set -euo pipefail
grounded=$1 graph=$2 out=$3
rm -rf "$out" && mkdir -p "$out"
"$grounded" run "$graph" --out "$out/run" --quiet --threads 1 --profile >"$out/stdout" 2>"$out/stderr"
grep -q '^profile of occurrence_csv: ' "$out/stderr"
grep -q '^CPU: ' "$out/stderr"
"$grounded" profile "$out/run" >"$out/table"
grep -q '^node  *calls  *wall s  *of run  *CPU s CPU/wall$' "$out/table"
grep -q 'more node(s) under 0.05 s' "$out/table"  # a run of milliseconds: every node under the default
"$grounded" profile "$out/run" --min-seconds 0 >"$out/all"
grep -Eq '^xmeans +2 +[0-9.]+ +[0-9.]+% +[0-9.]+ +[0-9]+%$' "$out/all"  # one point set and the close; CPU measured
! grep -q 'more node(s)' "$out/all"
"$grounded" profile "$out/run/results.json" | grep -q '^profile of occurrence_csv: '
set +e
"$grounded" profile "$out/no-such-run" 2>"$out/missing.err"
status=$?
set -e
[ "$status" -eq 2 ] && grep -q 'cannot read it' "$out/missing.err"
