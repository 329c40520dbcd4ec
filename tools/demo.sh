#!/bin/sh
# make demo: the seed's open-loop tests (Fig. 2); the GA tuning of the proposed SMC (Fig. 7);
# test cases 1 and 2 for the four controllers with Table IV measured and a plot of every run.
# Usage: tools/demo.sh BINDIR OUTDIR
set -eu
BIN=${1:-build/bin}
OUT=${2:-out/demo}
mkdir -p "$OUT/ga"
N=8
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
echo "demo [$step/$N] GA tuning of the proposed SMC, both planes -> $OUT/ga/smc-ga.yaml"
"$BIN/auv-ga" --plane both --out "$OUT/ga/smc-ga.yaml" --history "$OUT/ga/history.csv"
step=$((step + 1))
echo "demo [$step/$N] plotting the GA's convergence (Fig. 7) -> $OUT/ga/convergence.png"
gnuplot -e "in='$OUT/ga/history.csv'; out='$OUT/ga/convergence.png'" tools/plot_ga.gp
step=$((step + 1))
echo "demo [$step/$N] test cases 1 and 2, four controllers (Table IV) -> $OUT/table4/"
"$BIN/auv-table4" --controllers "pid,smc,$OUT/ga/smc-ga.yaml,fpdc" --out "$OUT/table4"
step=$((step + 1))
echo "demo [$step/$N] plotting each run -> $OUT/table4/*.png"
for csv in "$OUT"/table4/*.csv; do
    base=${csv%.csv}
    name=$(basename "$base")
    gnuplot -e "in='$csv'; out='$base.png'; title='$name'" tools/plot_run.gp
done
echo "demo: done."
echo "  open-loop tests: $OUT/openloop.png"
echo "  GA tuning:       $OUT/ga/smc-ga.yaml, $OUT/ga/convergence.png"
echo "  Table IV:        $OUT/table4/table4.md"
echo "  runs:            $OUT/table4/CONTROLLER-SCENARIO.{csv,json,png}"
