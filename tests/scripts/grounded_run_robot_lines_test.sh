#!/usr/bin/env bash
# A real robot's driver has lines of its own for the person running it (its cycle statistics as
# it closes, a refused real-time priority): `grounded run` prints them through its display, as a
# line of their own under the session's name, not glued onto a status line. The robot is the
# emulated WAM in a second process over CAN-over-UDP, driven by the wall-clock cycle thread of a
# real WAM; without an operator at a terminal the session refuses to set its first trial up, and
# the robot closes.
set -euo pipefail
grounded=$1 emulator=$2 out=$3
rm -rf "$out" && mkdir -p "$out"
"$emulator" --udp 0 --rigid >"$out/emulator.out" 2>"$out/emulator.err" &
emulator_pid=$!
trap 'kill $emulator_pid 2>/dev/null || true' EXIT
for _ in $(seq 100); do grep -q 'listening on udp' "$out/emulator.out" && break; sleep 0.1; done
port=$(sed -n 's/.*127\.0\.0\.1:\([0-9]*\).*/\1/p' "$out/emulator.out")
[ -n "$port" ]
printf '%s\n' 'protocol: wave' 'objects: ch5' 'select: [red_bucket]' 'trials: 1' 'look_first: false' \
  'sequence:' '  - {behaviour: wave, record: [proprio]}' >"$out/wave.yaml"
printf '%s\n' 'graph: robot_lines' 'nodes:' '  - id: session' '    type: hal.Session' \
  '    params: {protocol: wave.yaml}' '    outputs: {proprio: proprio}' >"$out/g.yaml"
status=0
"$grounded" run "$out/g.yaml" --hal "wam:udp:127.0.0.1:$port" --out "$out/run" </dev/null >"$out/stdout" 2>"$out/stderr" ||
  status=$?
[ "$status" -eq 1 ] || { cat "$out/stderr"; exit 1; }
# (a warning when a cycle overran: a loaded machine's deadlines, which the display must still show)
if ! grep -Eq '^\[session\] (warning: )?wam: cycle thread ran [0-9]+ cycles' "$out/stderr"; then
  cat "$out/stderr"
  # A deadline this machine missed before the cycle thread started (wam_udp_test.cc): not the display's fault.
  if grep -Eq 'did not answer|is silent|did not become READY|did not activate' "$out/stderr"; then exit 77; fi
  exit 1
fi
# The run stopped on the missing operator, or on a deadline this machine missed (the driver's
# real-time watchdogs at 500 Hz); either way the robot closed and said so.
grep -Eq 'without an operator at a terminal|WAM fault: ' "$out/stderr" || { cat "$out/stderr"; exit 1; }
# Every line of the driver's is the session's note or warning, none glued onto another.
if grep 'wam: ' "$out/stderr" | grep -Eqv '^\[session\] (warning: )?wam: '; then cat "$out/stderr"; exit 1; fi
# A refused real-time priority is a warning, which --quiet does not silence (the notes it does).
if grep -q 'SCHED_FIFO' "$out/stderr"; then
  grep -q '^\[session\] warning: wam: SCHED_FIFO' "$out/stderr" || { cat "$out/stderr"; exit 1; }
  "$grounded" run "$out/g.yaml" --hal "wam:udp:127.0.0.1:$port" --out "$out/run-quiet" --quiet </dev/null \
    >"$out/stdout-quiet" 2>"$out/stderr-quiet" || true
  if ! grep -q '^\[session\] warning: wam: SCHED_FIFO' "$out/stderr-quiet"; then
    cat "$out/stderr-quiet"
    if grep -Eq 'did not answer|is silent|did not become READY|did not activate' "$out/stderr-quiet"; then exit 77; fi
    exit 1
  fi
  if grep 'wam: ' "$out/stderr-quiet" | grep -qv '^\[session\] warning: wam: '; then cat "$out/stderr-quiet"; exit 1; fi
fi
