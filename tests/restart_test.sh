#!/bin/sh
# 100 kill -9 / restart cycles of the plant at random intervals (0.2 .. 0.8 s) against one
# target in real time: 0 target crashes, every restart accepted, the target's memory
# unchanged, and the recovery time (a new plant's first state -> first law command) measured.
# An outside observer (lcm-logger + restart-audit) checks every command: none computed from a
# restarted plant's state before the target accepted it, none moving a fin away from neutral.
# Usage: tests/restart_test.sh BINDIR   (make check-long; CI runs it)
set -u
BIN=${1:-build/bin}
. "$(dirname "$0")/lib.sh"
NS="unshare -n"
[ "$(id -u)" -eq 0 ] || NS="unshare -rn"
URL="udpm://239.255.76.67:7667?ttl=0"
N=${RESTART_CYCLES:-100}
cat >"$T/cycles.sh" <<EOS
ip link set lo up; ip link set lo multicast on; ip route add 224.0.0.0/4 dev lo
# the outside observer: every state and every command, for restart-audit
lcm-logger -f -q -c 'AUV_STATE|AUV_FIN_CMD' --lcm-url='$URL&recv_buf_size=4194304' "$T/restart.lcmlog" \\
    >"$T/logger.err" 2>&1 & lp=\$!
sleep 0.2
'$BIN/auv-target' --controller config/controller/smc-ga.yaml --scenario config/scenario/test-case-1.yaml \\
    --lcm-url '$URL' --run-id 51 --auto-rearm --stats "$T/stats.json" -q 2>"$T/target.err" & tp=\$!
sleep 0.5
i=0
while [ \$i -lt $N ]; do
    '$BIN/auv-plant' --scenario config/scenario/test-case-1.yaml --lcm-url '$URL' --run-id 51 \\
        --out /dev/null -q 2>/dev/null & pp=\$!
    sleep \$(awk -v s=\$i 'BEGIN { srand(s + 7); printf "%.2f", 0.2 + 0.6 * rand() }')
    kill -9 \$pp; wait \$pp 2>/dev/null
    # every 10th cycle the plant stays dead for 0.8 s: past the 0.5 s neutral time
    [ \$((i % 10)) -eq 9 ] && sleep 0.8
    i=\$((i + 1))
    [ \$i -eq 1 ] && grep VmRSS /proc/\$tp/status | awk '{print \$2}' >"$T/rss-1"
done
grep VmRSS /proc/\$tp/status | awk '{print \$2}' >"$T/rss-n"
kill -0 \$tp 2>/dev/null && echo alive >"$T/alive"
kill -TERM \$tp; wait \$tp; echo \$? >"$T/target.rc"
kill -INT \$lp; wait \$lp
EOS
$NS sh "$T/cycles.sh"
[ -f "$T/alive" ] && [ "$(cat "$T/target.rc")" = 0 ] && ok || bad "the target did not survive: $(cat "$T/target.err")"
r1=$(cat "$T/rss-1") rn=$(cat "$T/rss-n")
[ "$rn" -le $((r1 + r1 / 100)) ] && ok || bad "target memory grew from $r1 to $rn KiB"
acc=$(grep -o '"restarts_accepted": [0-9]*' "$T/stats.json" | awk '{print $2}')
rec=$(grep -o '"recovery_ms_max": [0-9.]*' "$T/stats.json" | awk '{print $2}')
[ "$acc" -ge $((N - 1)) ] && ok || bad "only $acc of $N restarts were accepted"
# no law command answered a state of a restarted plant before the target accepted it (its
# 5th consecutive state), and no neutral command moved a fin away from zero
audit=$("$BIN/../tests/restart-audit" "$T/restart.lcmlog") && ok ||
    bad "restart audit: ${audit:-no log}: $(cat "$T/logger.err")"
case "$audit" in *" neutral_commands=0 "*) bad "no neutral command in the 0.8 s outages: $audit" ;; *) ok ;; esac
echo "restart: observer: $audit"
echo "restart: $N kill -9 cycles: target alive, $acc restarts accepted, VmRSS $r1 -> $rn KiB, recovery at most $rec ms"
echo "restart: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
