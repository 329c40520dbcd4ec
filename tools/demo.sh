#!/bin/sh
# make demo: the seed's open-loop tests (Fig. 2), then test cases 1 and 2 for the four
# controllers with Table IV measured (out/demo/table4/table4.md) and a plot of every run.
# Usage: tools/demo.sh BINDIR OUTDIR
set -eu
BIN=${1:-build/bin}
OUT=${2:-out/demo}
mkdir -p "$OUT"
N=6
step=0
for k in direct zigzag turning; do
    step=$((step + 1))
    echo "demo [$step/$N] open-loop $k maneuver -> $OUT/openloop-$k.csv"
    "$BIN/auv-sim" --open-loop "$k" --out "$OUT/openloop-$k.csv"
done
step=$((step + 1))
echo "demo [$step/$N] plotting the open-loop tests -> $OUT/openloop.png"
gnuplot -e "dir='$OUT'; out='$OUT/openloop.png'" tools/plot_openloop.gp
step=$((step + 1))
echo "demo [$step/$N] test cases 1 and 2, four controllers (Table IV) -> $OUT/table4/"
"$BIN/auv-table4" --out "$OUT/table4"
step=$((step + 1))
echo "demo [$step/$N] plotting each run -> $OUT/table4/*.png"
for csv in "$OUT"/table4/*.csv; do
    base=${csv%.csv}
    name=$(basename "$base")
    gnuplot -e "in='$csv'; out='$base.png'; title='$name'" tools/plot_run.gp
done
echo "demo: done."
echo "  open-loop tests: $OUT/openloop.png"
echo "  Table IV:        $OUT/table4/table4.md"
echo "  runs:            $OUT/table4/CONTROLLER-SCENARIO.{csv,json,png}"
