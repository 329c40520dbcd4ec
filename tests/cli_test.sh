#!/bin/sh
# Command-line behaviour of the binaries, as a user meets it: help, version, exit codes,
# one-line errors naming file:line:column and key, and a clean stop on SIGTERM.
# Usage: tests/cli_test.sh BINDIR   (run from the top of the checkout)
set -u
BIN=${1:-build/bin}
SIM=$BIN/auv-sim
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
pass=0
fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }
expect_rc() { # want, description, command...
    want=$1; shift; what=$1; shift
    "$@" >"$T/out" 2>"$T/err"; rc=$?
    if [ "$rc" -eq "$want" ]; then ok; else bad "$what: exit $rc, expected $want ($(head -c 300 "$T/err"))"; fi
}
one_line_err() { # description, grep pattern
    n=$(wc -l <"$T/err")
    if [ "$n" -eq 1 ] && grep -q -- "$2" "$T/err"; then ok; else bad "$1: stderr was: $(cat "$T/err")"; fi
}

expect_rc 0 "--help" "$SIM" --help
grep -q -- "--open-loop" "$T/out" && ok || bad "--help does not describe --open-loop"
expect_rc 0 "--version" "$SIM" --version
grep -q "^auv-sim " "$T/out" && ok || bad "--version prints no version"
expect_rc 2 "unknown option" "$SIM" --bogus
expect_rc 2 "missing --open-loop" "$SIM"
one_line_err "missing --open-loop" "--open-loop KIND is required"
expect_rc 2 "unknown maneuver" "$SIM" --open-loop spiral
one_line_err "unknown maneuver" "unknown maneuver 'spiral'"

# a bad vehicle file: exit 2 and exactly one line with file:line:column: key: reason
sed 's/  W: 299 /  W: -299/' config/vehicle/remus100.yaml >"$T/bad.yaml"
line=$(grep -n 'W: -299' "$T/bad.yaml" | cut -d: -f1)
expect_rc 2 "bad vehicle" "$SIM" --open-loop direct --vehicle "$T/bad.yaml" --out "$T/x.csv"
one_line_err "bad vehicle" "$T/bad.yaml:$line:6: vehicle.mass.W: -299 N is out of range"
[ ! -s "$T/x.csv" ] && ok || bad "a bad config still produced output"
expect_rc 2 "missing file" "$SIM" --open-loop direct --vehicle "$T/none.yaml"
one_line_err "missing file" "$T/none.yaml:0:0: vehicle: cannot open"
expect_rc 2 "bad --set value" "$SIM" --open-loop direct --set vehicle.fins.limit_deg=95
one_line_err "bad --set value" "^auv-sim: error: --set:1:24: vehicle.fins.limit_deg: 95 deg is out of range"
expect_rc 2 "--set unknown document" "$SIM" --open-loop direct --set vehicel.mass.W=1
one_line_err "--set unknown document" "no document 'vehicel'"
expect_rc 2 "bad --dt" "$SIM" --open-loop direct --dt 0
one_line_err "bad --dt" "plant.sample_period: 0 s is out of range"
expect_rc 2 "bad --integrator" "$SIM" --open-loop direct --integrator euler
one_line_err "bad --integrator" "plant.integrator.method: expected one of cvode, rk4"

# a good run: the CSV starts with the documented columns, one row per sample
expect_rc 0 "direct course" "$SIM" --open-loop direct --duration 10 --out "$T/d.csv"
head -1 "$T/d.csv" | grep -q '^t,x,y,z,phi,theta,psi,u,v,w,p,q,r,rudder,elevator,thrust' && ok ||
    bad "CSV header: $(head -1 "$T/d.csv")"
rows=$(($(wc -l <"$T/d.csv") - 1))
[ "$rows" -eq 1001 ] && ok || bad "10 s at 100 Hz gave $rows rows, expected 1001"
expect_rc 0 "rk4 to stdout" "$SIM" --open-loop turning --integrator rk4 --duration 1 -q
[ "$(wc -l <"$T/out")" -eq 102 ] && ok || bad "rk4 to stdout: $(wc -l <"$T/out") lines"

# SIGTERM: exit 130, every row written is whole, the last one is the last sample reached
"$SIM" --open-loop zigzag --integrator rk4 --duration 86400 --out "$T/long.csv" 2>"$T/err" &
pid=$!
sleep 1
kill -TERM $pid
wait $pid
rc=$?
[ "$rc" -eq 130 ] && ok || bad "SIGTERM: exit $rc, expected 130"
grep -q "interrupted at t = " "$T/err" && ok || bad "SIGTERM: no note of the interruption"
nf=$(tail -1 "$T/long.csv" | awk -F, '{print NF}')
[ "$nf" -eq 22 ] && ok || bad "SIGTERM: last CSV row has $nf fields"
n=$(($(wc -l <"$T/long.csv") - 1))
[ "$n" -gt 100 ] && ok || bad "SIGTERM: only $n rows"

echo "cli: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
