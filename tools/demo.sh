#!/bin/sh
# make demo: the open-loop maneuvers of the seed's Fig. 2, as CSV and a PNG plot.
# Usage: tools/demo.sh BINDIR OUTDIR
set -eu
BIN=${1:-build/bin}
OUT=${2:-out/demo}
mkdir -p "$OUT"
step=0
for k in direct zigzag turning; do
    step=$((step + 1))
    echo "demo [$step/4] open-loop $k maneuver -> $OUT/openloop-$k.csv"
    "$BIN/auv-sim" --open-loop "$k" --out "$OUT/openloop-$k.csv"
done
echo "demo [4/4] plotting -> $OUT/openloop.png"
gnuplot -e "dir='$OUT'; out='$OUT/openloop.png'" tools/plot_openloop.gp
echo "demo: done. Open $OUT/openloop.png; the CSV columns are described in README.md."
