#!/bin/sh
# valgrind on short plant and target runs (lockstep PIL, 3 s of test case 1, in a private
# network namespace): 0 errors and nothing definitely lost in either process, and in auv-sim.
# Usage: tests/valgrind_test.sh BINDIR   (make valgrind; CI runs it)
set -u
BIN=${1:-build/bin}
. "$(dirname "$0")/lib.sh"
NS="unshare -n"
[ "$(id -u)" -eq 0 ] || NS="unshare -rn"
URL="udpm://239.255.76.67:7667?ttl=0"
VG="valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite --suppressions=$(pwd)/tests/valgrind.supp"
cat >"$T/vg.sh" <<EOS
ip link set lo up; ip link set lo multicast on; ip route add 224.0.0.0/4 dev lo
$VG --log-file="$T/vg-target.txt" '$BIN/auv-target' --controller config/controller/smc-ga.yaml \\
    --scenario config/scenario/test-case-1.yaml --lcm-url '$URL' --run-id 3 --lockstep \\
    --stats "$T/stats.json" -q & tp=\$!
$VG --log-file="$T/vg-plant.txt" '$BIN/auv-plant' --scenario config/scenario/test-case-1.yaml \\
    --lcm-url '$URL' --run-id 3 --lockstep --duration 3 --timeout 60 --out "$T/plant.csv" -q
echo \$? >"$T/plant.rc"
wait \$tp; echo \$? >"$T/target.rc"
EOS
$NS sh "$T/vg.sh"
for p in plant target; do
    rc=$(cat "$T/$p.rc")
    [ "$rc" = 0 ] && [ ! -s "$T/vg-$p.txt" ] && ok || bad "valgrind $p: exit $rc: $(head -20 "$T/vg-$p.txt")"
done
[ "$(($(wc -l <"$T/plant.csv") - 1))" -eq 301 ] && ok || bad "the run under valgrind did not finish"
$VG --log-file="$T/vg-sim.txt" "$BIN/auv-sim" --controller config/controller/fpdc.yaml \
    --scenario config/scenario/scenario-2.yaml --duration 5 --out /dev/null -q
rc=$?
[ $rc -eq 0 ] && [ ! -s "$T/vg-sim.txt" ] && ok || bad "valgrind auv-sim: exit $rc: $(head -20 "$T/vg-sim.txt")"
echo "valgrind: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
