#!/bin/sh
# make spy: lcm-spy with the project's Java types on its class path, inside the network
# namespace of a running PIL run (out/pil, started by 'make pil'), or of one it starts.
set -eu
BIN=${1:-build/bin}
OUT=${PIL_OUT:-out/pil}
JAR="$BIN/../java/auv_lcmtypes.jar"
CP="$JAR:/usr/share/java/lcm.jar:/usr/share/java/jchart2d.jar"
URL="udpm://239.255.76.67:7667?ttl=0"
if [ -z "${DISPLAY:-}" ]; then
    echo "spy: lcm-spy is a window: set DISPLAY (ssh -X, or a desktop), or run it under xvfb-run" >&2
    exit 1
fi
if [ "$(id -u)" -ne 0 ]; then
    echo "spy: joining the PIL's network namespace needs root (nsenter); run 'sudo make spy'" >&2
    exit 1
fi
pid=
[ -f "$OUT/pil.pid" ] && pid=$(cat "$OUT/pil.pid")
if [ -z "$pid" ] || ! kill -0 "$pid" 2>/dev/null; then
    echo "spy: no PIL run in $OUT; starting one (test case 1, proposed SMC, real time)"
    "$BIN/auv-pil" --controller config/controller/smc-ga.yaml \
        --scenario config/scenario/test-case-1.yaml --out "$OUT" >/dev/null 2>&1 &
    i=0
    while [ ! -f "$OUT/pil.pid" ] && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
    pid=$(cat "$OUT/pil.pid")
fi
echo "spy: lcm-spy in the network namespace of PIL process $pid ($URL)"
exec nsenter --net="/proc/$pid/ns/net" java -Djava.net.preferIPv4Stack=true -cp "$CP" \
    lcm.spy.Spy --lcm-url="$URL"
