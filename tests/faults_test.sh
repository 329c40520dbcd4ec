#!/bin/sh
# Faults: malformed and hostile datagrams on the target's port, in a private network
# namespace with the project's LC03 filter (as auv-pil and the deployment set it up).
# Usage: tests/faults_test.sh BINDIR   (from the top of the checkout)
set -u
BIN=${1:-build/bin}
. "$(dirname "$0")/lib.sh"
NS="unshare -n"
[ "$(id -u)" -eq 0 ] || NS="unshare -rn"
URL="udpm://239.255.76.67:7667?ttl=0"
SUITE=$BIN/../tests/packet-suite

cat >"$T/run.sh" <<EOS
ip link set lo up; ip link set lo multicast on; ip route add 224.0.0.0/4 dev lo
if [ "\$1" = filter ]; then
nft -f - <<'NFT'
table inet auv_lcm {
    chain input {
        type filter hook input priority 0; policy accept;
        udp dport 7667 @th,64,32 0x4c433033 counter drop
    }
}
NFT
fi
'$BIN/auv-target' --controller config/controller/pid.yaml --scenario config/scenario/test-case-1.yaml \
    --lcm-url '$URL' --run-id 5 --lockstep --stats "$T/stats-\$1.json" -q 2>"$T/target-\$1.err" &
tp=\$!
sleep 0.5
'$SUITE' --run-id 5 >"$T/sent-\$1.txt"
sleep 0.5
if kill -0 \$tp 2>/dev/null; then kill -TERM \$tp; wait \$tp; echo \$? >"$T/rc-\$1"; else wait \$tp; echo "died \$?" >"$T/rc-\$1"; fi
[ "\$1" = filter ] && nft list ruleset | grep -o 'packets [0-9]*' | awk '{print \$2}' >'$T/nft'
EOS

# 1. with the filter: every datagram refused and counted by class, no crash, 500 valid after
$NS sh "$T/run.sh" filter
[ "$(cat "$T/rc-filter")" = 0 ] && ok || bad "target with the filter: $(cat "$T/rc-filter") $(cat "$T/target-filter.err")"
get() { grep "^$1=" "$T/sent-filter.txt" | cut -d= -f2; }
lc02=$(get lc02_total)
lc03=$(get lc03_total)
total=$((lc02 + lc03))
[ "$total" -ge 8000 ] && ok || bad "the suite sent only $total datagrams"
sum=$(grep -o '"states": {[^}]*}' "$T/stats-filter.json" | grep -o '[0-9]*' | awk '{s += $1} END {print s}')
acc=$(grep -o '"accepted": [0-9]*' "$T/stats-filter.json" | awk '{print $2}')
want=$(($(get valid_before) + $(get valid_after)))
[ "$sum" -eq "$lc02" ] && ok || bad "classified $sum of $lc02 LC02 datagrams"
[ "$acc" -eq "$want" ] && ok || bad "accepted $acc states, $want were valid"
rej=$((sum - acc))
# each hostile kind lands in its class
for k in foreign:foreign nonfinite:nonfinite out_of_range:out_of_range stale:stale \
    duplicate:duplicate reordered:reordered replayed:replayed; do
    got=$(grep -o "\"${k#*:}\": [0-9]*" "$T/stats-filter.json" | awk '{print $2}')
    [ "$got" -eq "$(get "${k%%:*}")" ] && ok || bad "class ${k#*:}: $got, sent $(get "${k%%:*}")"
done
nft=$(cat "$T/nft")
awk -v a="$nft" -v b="$lc03" 'BEGIN{exit !(a >= 0.98 * b)}' && ok || bad "nftables dropped $nft of $lc03 LC03 fragments"
echo "faults: $total datagrams: $rej refused by the target ($(grep -o '"states": {[^}]*}' "$T/stats-filter.json")), $nft LC03 dropped by nftables, $acc valid accepted"

# 2. without the filter (information): LCM 1.3.1's receive thread and the crash pair
$NS sh "$T/run.sh" nofilter
echo "faults: without the LC03 filter the target: $(cat "$T/rc-nofilter") (died 139 = SIGSEGV in LCM's receive thread)"

echo "faults: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
