#!/usr/bin/env bash
# What `grounded run` prints on stderr when it is not a terminal (a log file, CI): plain lines,
# the scheduler's last one among them, with no carriage return or terminal escape to garble the
# log; with --quiet, nothing.
set -euo pipefail
grounded=$1 graph=$2 out=$3
rm -rf "$out" && mkdir -p "$out"
"$grounded" run "$graph" --out "$out/run" --threads 1 >"$out/stdout" 2>"$out/stderr"
grep -Eq '^\[grounded\] ([0-9]+)/\1 nodes done, [0-9]+ packets, [0-9]+ rounds, [0-9.]+ s$' "$out/stderr"
! grep -q $'[\r\033]' "$out/stderr"
"$grounded" run "$graph" --out "$out/quiet" --threads 1 --quiet >"$out/stdout" 2>"$out/quiet.err"
[ ! -s "$out/quiet.err" ]
