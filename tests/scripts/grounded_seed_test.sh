#!/usr/bin/env bash
# `--seed` takes a whole number from 0 to 2^64-1 and nothing else: a negative, too large or
# malformed seed is a command-line error that names it (exit status 2, nothing run), not a seed
# silently wrapped, saturated or ignored; a good one reaches the run's provenance.
set -euo pipefail
grounded=$1 graph=$2 out=$3
rm -rf "$out" && mkdir -p "$out"
for bad in -1 18446744073709551616 abc 0x10 ' 5' ''; do
  status=0
  "$grounded" run "$graph" --seed "$bad" --out "$out/bad" --quiet 2>"$out/stderr" || status=$?
  [ "$status" -eq 2 ] || { echo "--seed '$bad': exit status $status, expected 2"; exit 1; }
  grep -Fxq "command line: error: --seed $bad: expected a whole number from 0 to 18446744073709551615" "$out/stderr" ||
    { echo "--seed '$bad': unexpected message:"; cat "$out/stderr"; exit 1; }
  [ ! -e "$out/bad" ] || { echo "--seed '$bad': the run went ahead"; exit 1; }
  status=0
  "$grounded" validate "$graph" --seed "$bad" 2>/dev/null || status=$?
  [ "$status" -eq 2 ] || { echo "validate --seed '$bad': exit status $status, expected 2"; exit 1; }
done
"$grounded" run "$graph" --seed 18446744073709551615 --out "$out/good" --quiet
grep -q '"seed": 18446744073709551615,' "$out/good/results.json"
