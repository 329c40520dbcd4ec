# The real-time segment: wake-up latency and compute time histograms (1 us bins, from
# auv-target --hist) and the round trips state -> command (from the LCM log).
# gnuplot -e "hist='hist.csv'; log='log.csv'; out='latency.png'" tools/plot_rt.gp
set terminal pngcairo size 1500,500 font ",10"
set output out
set datafile separator ','
set grid
set multiplot layout 1,3 title "Real-time PIL segment, 100 Hz"
set logscale y
set xlabel 'latency [us]'; set ylabel 'cycles'
set title 'wake-up latency after the deadline'
plot hist using 1:($2 > 0 ? $2 : 1/0) every ::1 with impulses lw 2 title 'auv-target'
set title 'compute time per cycle (controller + publish)'
set xlabel 'time [us]'
plot hist using 1:($3 > 0 ? $3 : 1/0) every ::1 with impulses lw 2 lc rgb '#d62728' title 'auv-target'
set title 'round trip state -> command (LCM log)'
set xlabel 'round trip [us]'; set ylabel 'states'
bin(x) = 20 * floor(x / 20)
plot log using (bin($22)):(1) every ::2 smooth freq with boxes fs solid 0.5 lc rgb '#2ca02c' title '20 us bins'
unset multiplot
