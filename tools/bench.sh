#!/bin/sh
# make bench: speed and timing, each figure beside a baseline measured in the same run.
#   1. plant integration (bench-plant)    2. one controller step (bench-ctrl)
#   1b. auv-sim, the whole process, scenario 1, each integrator, writing its CSV
#   3. lockstep PIL throughput, with and without the LCM log, vs a bare LCM round trip
#   4. target loop at 100 Hz and 1 kHz vs cyclictest -m, its memory and threads beside a bare
#      LCM publisher's and cyclictest's, and its compute time per controller
#   5. round trip state -> command vs a bare LCM ping-pong of the same message sizes, and
#      the link's MAC per message
#   6. Monte Carlo scaling over MPI ranks
#   7. CPU time against wall time (no idle BLAS thread spins)
# Everything that uses LCM runs in a private network namespace with only loopback.
set -eu
BIN=${1:-build/bin}
OUT=${BENCH_OUT:-out/bench}
SECS=${BENCH_SECONDS:-30}
PRIO=80
mkdir -p "$OUT"
NS="unshare -n"
[ "$(id -u)" -eq 0 ] || NS="unshare -rn"
URL="udpm://239.255.76.67:7667?ttl=0"
cat >"$OUT/ns.sh" <<'EON'
ip link set lo up; ip link set lo multicast on; ip route add 224.0.0.0/4 dev lo 2>/dev/null
exec "$@"
EON

REPS=${BENCH_REPS:-5}
# the median of the numbers on standard input
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
# the wall time [s] of a whole command, to 0.1 ms (GNU time's %e has 10 ms steps, a seventh of
# an auv-sim run with RK4), less the start of the second date (CLOCK_BIAS, measured below:
# about 2 ms here)
CLOCK_BIAS=0
wall_of() {
    t0=$(date +%s%N)
    "$@" >/dev/null 2>&1 || { echo "  failed: $*" >&2; return 1; }
    t1=$(date +%s%N)
    awk -v a="$t0" -v b="$t1" -v c="$CLOCK_BIAS" 'BEGIN { printf "%.4f\n", (b - a - c) / 1e9 }'
}
CLOCK_BIAS=$(for i in 1 2 3 4 5 6 7; do
    t0=$(date +%s%N)
    t1=$(date +%s%N)
    echo $((t1 - t0))
done | median)

echo "== 1. plant integration"
"$BIN/bench-plant" | tee "$OUT/bench-plant.txt"
echo
echo "== 1b. auv-sim, the whole process as a user runs it: closed loop, proposed SMC, scenario 1"
echo "       (450 s), writing its CSV; median of $REPS; baseline: bench-plant's open loop above"
echo "       (each run writes a new file: the last run's is removed before the clock starts, since"
echo "       replacing 23 MB costs ext4 another 15-30 ms to free its blocks, not the simulator's work)"
for m in cvode rk4; do
    w=$(for i in $(seq "$REPS"); do
        rm -f "$OUT/sim-$m.csv"
        wall_of "$BIN/auv-sim" --controller config/controller/smc-ga.yaml \
            --scenario config/scenario/scenario-1.yaml --integrator "$m" --out "$OUT/sim-$m.csv" -q
    done | median)
    ol=$(sed -n "s/^  $m *: *\([0-9]*\)x real time.*/\1/p" "$OUT/bench-plant.txt")
    goal=2000
    [ "$m" = rk4 ] && goal=10000
    awk -v w="$w" -v ol="$ol" -v m="$m" -v g="$goal" -v sz="$(stat -c %s "$OUT/sim-$m.csv")" 'BEGIN {
        f = 450 / w
        printf "  %-5s %.3f s, %6.0fx real time (%.0f MB of CSV); %.2f of bench-plant'"'"'s open loop (%sx); goal >= %dx: %s\n",
            m, w, f, sz / 1e6, f / ol, ol, g, (f >= g) ? "met" : "NOT met" }'
done
echo
echo "== 2. controller step"
"$BIN/bench-ctrl"
echo
echo "== 3. lockstep PIL, test case 1 (16,001 steps), proposed SMC, the whole auv-pil run (median"
echo "      of $REPS), against the round trip of a bare LCM ping-pong (bench-rtt) measured now"
$NS sh "$OUT/ns.sh" sh -c "
    chrt -f $PRIO '$BIN/bench-rtt' pong --lcm-url '$URL' & pp=\$!
    sleep 0.3
    '$BIN/bench-rtt' ping --mode bare --lcm-url '$URL' >'$OUT/rtt-bare-3.txt'
    kill \$pp"
set -- $(cat "$OUT/rtt-bare-3.txt")
r50=$2
for log in with without; do
    a=
    [ "$log" = without ] && a=--no-log
    w=$(for i in $(seq "$REPS"); do
        # shellcheck disable=SC2086
        wall_of "$BIN/auv-pil" --controller config/controller/smc-ga.yaml \
            --scenario config/scenario/test-case-1.yaml --lockstep $a --out "$OUT/lockstep-$log"
    done | median)
    awk -v w="$w" -v r="$r50" -v l="$log" 'BEGIN {
        s = 16001 / w; lim = 1e6 / r
        printf "  %-7s the LCM log: %.2f s, %6.0f steps/s = %.2f of the transport'"'"'s limit (1 / bare round trip p50 %s us = %.0f steps/s)%s\n",
            l, w, s, s / lim, r, lim, (l == "with") ? sprintf("; goal >= 15000 steps/s: %s", (s >= 15000) ? "met" : "NOT met") : "" }'
done
if [ -f "$OUT/lockstep-with/run.lcmlog" ]; then
    # the log is whole: as many records as the run sent (3 messages a step)
    n=$(python3 -c 'import struct, sys
d = open(sys.argv[1], "rb").read(); i = n = 0
while i + 28 <= len(d):
    _, _, _, c, l = struct.unpack(">IqqII", d[i:i + 28]); i += 28 + c + l; n += 1
print(n)' "$OUT/lockstep-with/run.lcmlog")
    echo "  the last run's log: $n records (the run sent at least $((3 * 16001)))"
fi

# cyclictest's histogram (-h) to p50 and p99 [us]
cyc_pct() { # file
    awk '/^[0-9]+ +[0-9]+/ { n[$1 + 0] = $2 + 0; tot += $2 }
        /Max Latencies/ { max = $4 + 0 }
        END { a = 0; p50 = p99 = -1
              for (i = 0; i <= 20000; i++) { a += n[i]
                  if (p50 < 0 && a >= 0.5 * tot) p50 = i
                  if (p99 < 0 && a >= 0.99 * tot) p99 = i }
              printf "%d %d %d", p50 + 1, p99 + 1, max }' "$1"
}
jget() { # file key [sub] -> the number (jq: the JSON as parsed, not as laid out)
    jq -r ".$2${3:+.$3}" "$1"
}

echo
echo "== 4. target loop under SCHED_FIFO $PRIO, ${SECS} s each, beside cyclictest -m -p $PRIO"
for hz in 100 1000; do
    per=$(awk "BEGIN{print 1.0/$hz}")
    us=$(awk "BEGIN{print 1000000/$hz}")
    loops=$((SECS * hz))
    "$BIN/auv-pil" --controller config/controller/smc-ga.yaml \
        --scenario config/scenario/test-case-1.yaml --duration "$SECS" --no-log \
        --out "$OUT/rt-$hz" --target-args "--priority $PRIO --set plant.sample_period=$per" \
        --plant-args "--set plant.sample_period=$per" 2>"$OUT/rt-$hz.err" ||
        { echo "  auv-pil at $hz Hz failed:"; tail -3 "$OUT/rt-$hz.err"; exit 1; }
    cyclictest -m -p "$PRIO" -i "$us" -l "$loops" -h 20000 -q >"$OUT/cyclictest-$hz.txt" 2>&1
    set -- $(cyc_pct "$OUT/cyclictest-$hz.txt")
    c50=$1 c99=$2 cmax=$3
    f="$OUT/rt-$hz/target-stats.json"
    t50=$(jget "$f" wake_latency_us p50)
    t99=$(jget "$f" wake_latency_us p99)
    tmax=$(jget "$f" wake_latency_us max)
    k50=$(jget "$f" compute_us p50)
    k99=$(jget "$f" compute_us p99)
    kmax=$(jget "$f" compute_us max)
    pf="minor $(jget "$f" page_faults_in_loop minor), major $(jget "$f" page_faults_in_loop major)"
    ovr=$(jget "$f" overruns)
    cyc=$(jget "$f" cycles)
    echo "  $hz Hz: target wake-up p50 $t50 p99 $t99 max $tmax us; cyclictest p50 $c50 p99 $c99 max $cmax us"
    echo "         compute p50 $k50 p99 $k99 max $kmax us; $cyc cycles, $ovr overruns; page faults in the loop: $pf"
    awk -v a="$t50" -v b="$c50" -v c="$t99" -v d="$c99" 'BEGIN {
        printf "         goal p50 <= cyclictest p50 + 20 us: %s; p99 <= 1.5 x cyclictest p99 + 50 us: %s\n",
            (a <= b + 20) ? "met" : "NOT met", (c <= 1.5 * d + 50) ? "met" : "NOT met" }'
done

# what the loop holds: auv-target's own figures (its --stats, read at the end of the 100 Hz
# run) beside a bare LCM publisher under mlockall (bench-lcmpub: no receive thread, no
# config) and cyclictest -m, both measured now
f="$OUT/rt-100/target-stats.json"
trss=$(jget "$f" memory_kib rss)
thwm=$(jget "$f" memory_kib hwm)
tthr=$(jget "$f" threads)
set -- $($NS sh "$OUT/ns.sh" "$BIN/bench-lcmpub" --seconds 3 --lcm-url "$URL")
prss=$1 phwm=$2 pthr=$3
cyclictest -m -p "$PRIO" -i 10000 -l 300 -q >/dev/null 2>&1 &
cp=$!
sleep 2
crss=$(awk '/^VmRSS:/ {print $2}' /proc/$cp/status)
chwm=$(awk '/^VmHWM:/ {print $2}' /proc/$cp/status)
cthr=$(awk '/^Threads:/ {print $2}' /proc/$cp/status)
wait $cp || true
echo "  memory under mlockall (VmRSS / VmHWM, MiB) and threads:"
awk -v a="$trss" -v b="$thwm" -v c="$tthr" -v d="$prss" -v e="$phwm" -v f2="$pthr" \
    -v g="$crss" -v h="$chwm" -v i="$cthr" 'BEGIN {
    printf "    auv-target (proposed SMC, test case 1): %.1f / %.1f MiB, %d threads\n", a / 1024, b / 1024, c
    printf "    bare LCM publisher (bench-lcmpub):      %.1f / %.1f MiB, %d threads\n", d / 1024, e / 1024, f2
    printf "    cyclictest -m:                          %.1f / %.1f MiB, %d threads\n", g / 1024, h / 1024, i
    printf "    target / publisher: %.2f x; goal <= 8 MiB and <= 2 threads: %s\n", b / e,
        (a <= 8192 && b <= 8192 && c <= 2) ? "met" : "NOT met" }'

# the same loop (100 Hz, wall clock, SCHED_FIFO) with each of the four controllers: what one
# cycle of auv-target costs with each, LCM drain and publish included
CSECS=${BENCH_CTRL_SECONDS:-10}
echo "  compute per cycle in the loop, each controller at 100 Hz for $CSECS s:"
for c in pid fpdc smc smc-ga; do
    "$BIN/auv-pil" --controller "config/controller/$c.yaml" \
        --scenario config/scenario/test-case-1.yaml --duration "$CSECS" --no-log \
        --out "$OUT/rt-ctrl-$c" --target-args "--priority $PRIO" 2>"$OUT/rt-ctrl-$c.err" ||
        { echo "  auv-pil with $c failed:"; tail -3 "$OUT/rt-ctrl-$c.err"; exit 1; }
    f="$OUT/rt-ctrl-$c/target-stats.json"
    printf "    %-7s compute p50 %s p99 %s max %s us; %s cycles, %s overruns\n" "$c" \
        "$(jget "$f" compute_us p50)" "$(jget "$f" compute_us p99)" "$(jget "$f" compute_us max)" \
        "$(jget "$f" cycles)" "$(jget "$f" overruns)"
done

echo
echo "== 5. round trip state -> command on loopback (5000 each, after 50 warm-up)"
$NS sh "$OUT/ns.sh" sh -c "
    chrt -f $PRIO '$BIN/bench-rtt' pong --lcm-url '$URL' & pp=\$!
    sleep 0.3
    '$BIN/bench-rtt' ping --mode bare --lcm-url '$URL' >'$OUT/rtt-bare.txt'
    kill \$pp
    '$BIN/auv-target' --controller config/controller/smc-ga.yaml \
        --scenario config/scenario/test-case-1.yaml --lcm-url '$URL' --run-id 9 --lockstep \
        --priority $PRIO -q & tp=\$!
    sleep 0.5
    '$BIN/bench-rtt' ping --mode target --run-id 9 --lcm-url '$URL' >'$OUT/rtt-target.txt'
    kill \$tp; wait \$tp 2>/dev/null || true"
set -- $(cat "$OUT/rtt-bare.txt")
b50=$2 b99=$3 bmax=$4
set -- $(cat "$OUT/rtt-target.txt")
p50=$2 p99=$3 pmax=$4
echo "  bare LCM ping-pong:   p50 $b50 p99 $b99 max $bmax us"
echo "  auv-target (lockstep): p50 $p50 p99 $p99 max $pmax us"
awk -v a="$p50" -v b="$b50" 'BEGIN { printf "  ratio at p50: %.2f (goal <= 1.3): %s\n", a / b, (a <= 1.3 * b) ? "met" : "NOT met" }'

set -- $("$BIN/bench-mac")
echo "  the link's MAC (keyed BLAKE2b-128) on a $1-byte state: tag $2 ns, check $3 ns; a copy"
echo "  of the message $4 ns; goal <= 2000 ns each: $(awk -v a="$2" -v b="$3" 'BEGIN{print (a <= 2000 && b <= 2000) ? "met" : "NOT met"}')"

echo
echo "== 6. Monte Carlo scaling: 1000 runs of test case 1 (proposed SMC, RK4), auv-mc built with"
echo "      MPI, one thread per rank: 1 rank (the baseline) against 2 ranks, the same runs"
if command -v mpirun >/dev/null 2>&1 && [ -x build/mpi/bin/auv-mc ]; then # (make mpi-bins)
    MR="mpirun --oversubscribe"
    [ "$(id -u)" -eq 0 ] && MR="mpirun --allow-run-as-root --oversubscribe"
    mcrun() { # ranks outdir
        $MR -np "$1" build/mpi/bin/auv-mc --controller config/controller/smc-ga.yaml \
            --scenario config/scenario/test-case-1.yaml --runs 1000 --integrator rk4 --jobs 1 \
            --out "$2" -q >/dev/null 2>&1
        jget "$2/summary.json" wall_s
    }
    w1=$(mcrun 1 "$OUT/mc1")
    w2=$(mcrun 2 "$OUT/mc2")
    same=no
    cmp -s "$OUT/mc1/runs.csv" "$OUT/mc2/runs.csv" && same=yes
    # The machine's own ceiling, the baseline of the speed-up: two independent processes of
    # one job at once, 500 runs each (the 2-rank run's work without MPI). Two vCPUs need not
    # be two cores' worth: here two such processes each ran 1.4 times longer than one alone.
    half() { build/bin/auv-mc --controller config/controller/smc-ga.yaml \
        --scenario config/scenario/test-case-1.yaml --runs 500 --integrator rk4 --jobs 1 \
        --out "$1" -q >/dev/null 2>&1; }
    t0=$(date +%s.%N)
    half "$OUT/mc-half1" & hp=$!
    half "$OUT/mc-half2"
    wait $hp
    wp=$(echo "$t0 $(date +%s.%N)" | awk '{print $2 - $1}')
    awk -v a="$w1" -v b="$w2" -v p="$wp" -v s="$same" 'BEGIN {
        printf "  1 rank:  %.2f s, %.1f runs/s\n  2 ranks: %.2f s, %.1f runs/s\n", a, 1000 / a, b, 1000 / b
        printf "  two processes of 500 runs at once, no MPI (the machine'"'"'s ceiling): %.2f s, %.2fx\n", p, a / p
        printf "  speed-up %.2fx, %.0f %% of the ceiling (goal >= 1.8x): %s; results identical: %s\n",
            a / b, 100 * p / b, (a / b >= 1.8) ? "met" : "NOT met", s }'
else
    echo "  skipped: no MPI (apt-get install libopenmpi-dev openmpi-bin)"
fi

echo
echo "== 7. CPU time against wall time: a tool asks for its threads and no BLAS thread spins"
# GNU time (package time) gives a command's user and system time; a tool's CPU time should be
# its wall time times the threads it asked for (OpenBLAS, where it provides LAPACK, starts a
# thread per core at load; the design asks it for one and shuts the others down). auv-sim's
# CSV formatters wait for rows: with CVODE they are idle most of the run.
cpu_of() { # command... -> "wall cpu" [s]
    /usr/bin/time -f "%e %U %S" -o "$OUT/time.txt" "$@" >/dev/null 2>&1
    awk '{ printf "%.2f %.2f", $1, $2 + $3 }' "$OUT/time.txt"
}
set -- $(cpu_of "$BIN/auv-sim" --controller config/controller/smc-ga.yaml \
    --scenario config/scenario/scenario-1.yaml --out "$OUT/sim-cpu.csv" -q)
echo "  auv-sim, scenario 1 (CVODE; 1 thread and 2 CSV formatters): wall $1 s, CPU $2 s, ratio $(awk -v w="$1" -v c="$2" 'BEGIN{printf "%.2f", c / w}')"
set -- $(cpu_of "$BIN/auv-mc" --controller config/controller/smc-ga.yaml \
    --scenario config/scenario/test-case-1.yaml --runs 200 --integrator rk4 --jobs 2 \
    --out "$OUT/mc-cpu" -q)
echo "  auv-mc, 200 runs, --jobs 2 (2 threads): wall $1 s, CPU $2 s, ratio $(awk -v w="$1" -v c="$2" 'BEGIN{printf "%.2f", c / w}')"
