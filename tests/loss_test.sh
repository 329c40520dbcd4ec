#!/bin/sh
# Packet loss (nftables, numgen random) on every LCM datagram for 60 s of real-time PIL:
# 10 % loss: no failsafe, the target's loss counter within 2 points of the injected loss, and
# the tracking metrics beside the loss-free run; 30 % loss: reported. About 3 minutes.
# The target is bounded by --duration: at 30 % loss all three copies of the plant's end-of-run
# message are lost in about 1 run of 40, and the target, a daemon, would otherwise wait on
# (and latch its failsafe 2 s after the end, which is not the loss under test).
# Usage: tests/loss_test.sh BINDIR   (make check-long; CI runs it)
set -u
BIN=${1:-build/bin}
. "$(dirname "$0")/lib.sh"
NS="unshare -n"
[ "$(id -u)" -eq 0 ] || NS="unshare -rn"
URL="udpm://239.255.76.67:7667?ttl=0"
SECS=${LOSS_SECONDS:-60}
cat >"$T/loss.sh" <<EOS
ip link set lo up; ip link set lo multicast on; ip route add 224.0.0.0/4 dev lo
if [ "\$1" -gt 0 ]; then
nft -f - <<NFT
table inet auv_loss {
    chain input {
        type filter hook input priority 0; policy accept;
        udp dport 7667 numgen random mod 100 < \$1 counter drop
    }
}
NFT
fi
'$BIN/auv-target' --controller config/controller/smc-ga.yaml --scenario config/scenario/test-case-1.yaml \\
    --lcm-url '$URL' --run-id 41 --stats "$T/loss-\$1.json" --duration $((SECS + 1)).5 -q & tp=\$!
'$BIN/auv-plant' --scenario config/scenario/test-case-1.yaml --lcm-url '$URL' --run-id 41 \\
    --duration $SECS --out /dev/null --metrics "$T/loss-\$1-metrics.json" -q
wait \$tp
EOS
for pct in 0 10 30; do
    $NS sh "$T/loss.sh" $pct
done
for pct in 0 10 30; do
    f=$T/loss-$pct.json
    lost=$(num "$f" states_lost)
    got=$(num "$f" states_received)
    fs=$(grep -o '"failsafe_events": [0-9]*' "$f" | awk '{print $2}')
    ratio=$(awk -v l="$lost" -v g="$got" 'BEGIN{printf "%.2f", 100 * l / (l + g)}')
    jh=$(num "$T/loss-$pct-metrics.json" J_horizontal)
    jv=$(num "$T/loss-$pct-metrics.json" J_vertical)
    echo "loss: injected $pct %: measured $ratio % of states lost ($lost of $((lost + got))), failsafe events $fs, J_horizontal $jh, J_vertical $jv"
    if [ "$pct" -eq 10 ]; then
        [ "$fs" -eq 0 ] && ok || bad "10 % loss latched the failsafe"
        awk -v r="$ratio" 'BEGIN{exit !(r >= 8 && r <= 12)}' && ok || bad "10 % injected, $ratio % counted"
    fi
    if [ "$pct" -eq 0 ]; then
        [ "$lost" -eq 0 ] && ok || bad "no loss injected, $lost states counted lost"
    fi
done
echo "loss: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
