#!/bin/sh
# Two hosts: the PIL across a real link. Two network namespaces joined by a veth pair stand
# for the host PC (auv-plant, lcm-logger) and the SBC (auv-target); LCM multicast with TTL 1
# and the multicast route on the link's interface, the LC03 filter loaded on both sides.
# Nothing leaves the two namespaces (their only interfaces are lo and the veth ends).
#   1. lockstep, test case 1 (160 s): the plant's CSV and metrics equal the single-host run
#   2. real time, TWOHOST_SECONDS (default 30) of test case 1: timing statistics (the
#      target's loop, the plant's pacing, the round trip seen by lcm-logger on the host)
#   3. the same with a one-way link delay of TWOHOST_DELAY_MS (default 20) through the relay
# Usage: tests/twohost_test.sh BINDIR   (root: ip netns)
set -u
BIN=${1:-build/bin}
. "$(dirname "$0")/lib.sh"
SECS=${TWOHOST_SECONDS:-30}
DMS=${TWOHOST_DELAY_MS:-20}
SC=config/scenario/test-case-1.yaml
CT=config/controller/smc-ga.yaml
if [ "$(id -u)" -ne 0 ]; then
    echo "twohost: skipped: needs root for ip netns"
    exit 0
fi
H=auvhost$$
S=auvsbc$$
cleanup() {
    ip netns del "$H" 2>/dev/null
    ip netns del "$S" 2>/dev/null
    rm -rf "$T"
}
trap cleanup EXIT
trap 'exit 130' INT TERM
ip netns add "$H" && ip netns add "$S" || { bad "ip netns add"; exit 1; }
# the veth pair is created inside the host namespace with its peer in the SBC namespace
ip -n "$H" link add eth-sbc type veth peer name eth-host netns "$S" || { bad "veth"; exit 1; }
ip -n "$H" addr add 10.77.0.1/30 dev eth-sbc
ip -n "$S" addr add 10.77.0.2/30 dev eth-host
for n in "$H:eth-sbc" "$S:eth-host"; do
    ns=${n%%:*}
    dev=${n#*:}
    ip -n "$ns" link set lo up
    ip -n "$ns" link set "$dev" up multicast on
    ip -n "$ns" route add 224.0.0.0/4 dev "$dev" # the multicast route: the link
    ip netns exec "$ns" nft -f config/nftables/auv-lcm.nft || bad "nft in $ns"
done
# the link works, and only the link exists (no default route in either namespace)
ip -n "$H" -br link show eth-sbc | grep -q "UP" && ip -n "$S" -br link show eth-host | grep -q "UP" &&
    ok || bad "the link is not up"
[ -z "$(ip -n "$S" route show default)" ] && [ -z "$(ip -n "$H" route show default)" ] && ok ||
    bad "a namespace has a default route"
URL="udpm://239.255.76.67:7667?ttl=1"
# (background processes are started with ip netns exec itself, which execs the command, so
# that their pid is the program's and a signal reaches it)
inh() { ip netns exec "$H" "$@"; }

# --- 1. lockstep across the link equals the single-host run
"$BIN/auv-pil" --controller "$CT" --scenario "$SC" --lockstep --no-log --run-id 5 \
    --out "$T/single" 2>"$T/single.err" && ok || bad "single-host auv-pil: $(tail -3 "$T/single.err")"
ip netns exec "$S" "$BIN/auv-target" --controller "$CT" --scenario "$SC" --lcm-url "$URL" --run-id 5 \
    --lockstep --stats "$T/ls-target.json" -q 2>"$T/ls-target.err" &
tp=$!
inh "$BIN/auv-plant" --scenario "$SC" --lcm-url "$URL" --run-id 5 --lockstep \
    --out "$T/ls-plant.csv" --metrics "$T/ls-metrics.json" --label "proposed SMC" \
    2>"$T/ls-plant.err" && ok || bad "two-host lockstep plant: $(tail -3 "$T/ls-plant.err")"
wait $tp && ok || bad "two-host lockstep target: $(tail -3 "$T/ls-target.err")"
rows=$(($(wc -l <"$T/ls-plant.csv") - 1))
cmp -s "$T/ls-plant.csv" "$T/single/plant.csv" && ok ||
    bad "two-host lockstep CSV differs from the single-host run ($rows rows)"
same_metrics "$T/single/metrics.json" "$T/ls-metrics.json" "single host against two hosts"
echo "twohost: lockstep: $rows samples of test case 1, CSV identical to the single-host run: $(cmp -s "$T/ls-plant.csv" "$T/single/plant.csv" && echo yes || echo NO)"
echo "twohost: lockstep: $(grep -o '"J_horizontal": [-0-9.e+]*' "$T/ls-metrics.json" | head -1), $(grep -o '"J_vertical": [-0-9.e+]*' "$T/ls-metrics.json" | head -1)"

# --- 2. and 3. real time, with lcm-logger on the host (as on a real host PC)
stat() { grep -o "\"$2\": {[^}]*}" "$1" | head -1; }
realtime() { # label, target url, delay-ms (0: none)
    lbl=$1
    turl=$2
    d=$3
    rp=
    if [ "$d" -gt 0 ]; then
        ip netns exec "$S" "$BIN/../tests/relay" --wire --link-port 7667 --local-port 7668 --delay-ms "$d" \
            >"$T/$lbl-relay.txt" 2>&1 &
        rp=$!
        sleep 0.3
    fi
    ip netns exec "$H" lcm-logger -f -q --lcm-url="$URL" "$T/$lbl.lcmlog" >/dev/null 2>&1 &
    lp=$!
    ip netns exec "$S" "$BIN/auv-target" --controller "$CT" --scenario "$SC" --lcm-url "$turl" --run-id 9 \
        --cpu 1 --stats "$T/$lbl-target.json" --duration $((SECS + 10)) -q 2>"$T/$lbl-target.err" &
    tp=$!
    sleep 0.5
    inh "$BIN/auv-plant" --scenario "$SC" --lcm-url "$URL" --run-id 9 --duration "$SECS" \
        --out "$T/$lbl-plant.csv" --metrics "$T/$lbl-metrics.json" --label rt \
        2>"$T/$lbl-plant.err" && ok || bad "$lbl: plant: $(tail -3 "$T/$lbl-plant.err")"
    # the target ends with the run (AUV_RUN end), through the relay too
    wait $tp && ok || bad "$lbl: target: $(tail -3 "$T/$lbl-target.err")"
    sleep 0.3
    kill -INT $lp 2>/dev/null
    wait $lp 2>/dev/null
    if [ -n "$rp" ]; then
        kill -TERM $rp
        wait $rp
    fi
    "$BIN/auv-log2csv" --run-id 9 "$T/$lbl.lcmlog" --out "$T/$lbl-log.csv" 2>/dev/null && ok ||
        bad "$lbl: log2csv"
    # round trip seen from the host: command log time minus state log time (lcm-logger)
    awk -F, 'NR > 1 && $22 != "" { print $22 / 1000 }' "$T/$lbl-log.csv" | sort -n >"$T/$lbl-rtt"
    n=$(wc -l <"$T/$lbl-rtt")
    p50=$(awk -v n="$n" 'NR == int(n * 0.5) + 1' "$T/$lbl-rtt")
    p99=$(awk -v n="$n" 'NR == int(n * 0.99) + 1' "$T/$lbl-rtt")
    mx=$(tail -1 "$T/$lbl-rtt")
    samples=$((SECS * 100 + 1))
    cycles=$(num "$T/$lbl-target.json" cycles)
    echo "twohost: $lbl: target $(num "$T/$lbl-target.json" cycles) cycles," \
        "$(num "$T/$lbl-target.json" overruns) overruns, wake-up $(stat "$T/$lbl-target.json" wake_latency_us)," \
        "compute $(stat "$T/$lbl-target.json" compute_us) us"
    echo "twohost: $lbl: plant $(grep -o 'paced: .*' "$T/$lbl-plant.err")"
    echo "twohost: $lbl: round trip over the link (host's log): $n commands, p50 $p50 ms, p99 $p99 ms, max $mx ms"
    [ -n "$rp" ] && echo "twohost: $lbl: relay $(tr '\n' ' ' <"$T/$lbl-relay.txt")"
    # every state reached the target, none lost. Two free-running 100 Hz clocks would put a
    # state right at the target's wake-up in some runs (two states in one cycle, one
    # superseded, none in the next: a stale cycle; 73 % to 100 % of the samples answered
    # before the plant locked its phase, plant/phase.h): with the lock, nearly all are.
    recv=$(num "$T/$lbl-target.json" states_received)
    [ "${recv:-0}" -ge $((samples - 10)) ] && [ "$(num "$T/$lbl-target.json" states_lost)" = 0 ] &&
        ok || bad "$lbl: the target received ${recv:-0} of $samples states"
    [ "${cycles:-0}" -ge $((SECS * 100 - 50)) ] && ok || bad "$lbl: target ran ${cycles:-0} cycles"
    [ "$n" -ge $((samples * 97 / 100)) ] && ok || bad "$lbl: $n of $samples commands in the host's log"
    # (stale cycles also count the target's cycles before the plant starts and after it ends;
    # a superseded state is the phase's own failure: measured 727 of 3001 behind the 20 ms
    # link before the lock; with it 0 to 2 on an idle machine, 40 beside a sanitizer build,
    # hence the 5 % bound)
    su=$(num "$T/$lbl-target.json" states_superseded)
    [ "${su:-9999}" -le $((samples * 5 / 100)) ] && ok || bad "$lbl: ${su:-?} of $samples states superseded"
    echo "twohost: $lbl: target received $recv states ($(num "$T/$lbl-target.json" states_superseded) superseded), $(num "$T/$lbl-target.json" stale_cycles) stale cycles"
    # the round trip: twice the one-way delay, plus the wait for the target's wake-up, which
    # the plant's phase lock holds at half a period modulo the period (5 ms at 100 Hz)
    awk -v p="$p50" -v d="$d" 'BEGIN { r = (p - 2 * d) % 10; exit !(p >= 2 * d && r >= 3.5 && r <= 6.5) }' &&
        ok || bad "$lbl: round trip p50 $p50 ms with a one-way delay of $d ms (want 2 x $d + 5 mod 10)"
    grep -q "phase lock: answers arrived" "$T/$lbl-plant.err" && ok || bad "$lbl: the plant did not report its phase lock"
    # and the vehicle is controlled: at the end the heading is within 5 deg of the reference
    e=$(tail -1 "$T/$lbl-plant.csv" | awk -F, '{ e = ($7 - $23) * 57.29578; print e < 0 ? -e : e }')
    awk -v e="$e" 'BEGIN { exit !(e < 5) }' && ok || bad "$lbl: heading error $e deg at the end"
    echo "twohost: $lbl: heading error at t = $SECS s: $e deg"
}
realtime "realtime" "$URL" 0
# the SBC's target behind the slow link: it listens on the relay's local port
realtime "delay${DMS}ms" "udpm://239.255.76.67:7668?ttl=0" "$DMS"

echo "twohost: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
