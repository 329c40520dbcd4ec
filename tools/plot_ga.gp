# GA convergence, like the seed's Fig. 7: best and mean fitness, and the best switching gain
# and boundary layer, per generation, for the heading and depth planes.
# gnuplot -e "in='history.csv'; out='convergence.png'" tools/plot_ga.gp
set terminal pngcairo size 1400,900 font ",10"
set output out
set datafile separator ','
r2d = 180.0 / pi
set grid
set key top right
set multiplot layout 2,2 title "GA convergence (seed 3.1, Algorithm 1)"
set xlabel 'generation'
set title 'heading: fitness J_{horizontal} (Eq. 26)'
set ylabel 'J [rad^2 s]'
plot in using 2:(strcol(1) eq 'heading' ? $3 : 1/0) with linespoints pt 7 ps 0.6 title 'best', \
     '' using 2:(strcol(1) eq 'heading' ? $4 : 1/0) with linespoints pt 6 ps 0.6 title 'mean'
set title 'heading: switching gain and boundary layer of the best'
set ylabel 'eta [deg/s], phi [deg]'
plot in using 2:(strcol(1) eq 'heading' ? $5 * r2d : 1/0) with linespoints pt 7 ps 0.6 title 'eta_{S-G}', \
     '' using 2:(strcol(1) eq 'heading' ? $6 * r2d : 1/0) with linespoints pt 5 ps 0.6 title 'phi_{B-L-T}'
set title 'depth: fitness J_{vertical} (Eq. 26)'
set ylabel 'J [m^2 s + rad^2 s]'
plot in using 2:(strcol(1) eq 'depth' ? $3 : 1/0) with linespoints pt 7 ps 0.6 title 'best', \
     '' using 2:(strcol(1) eq 'depth' ? $4 : 1/0) with linespoints pt 6 ps 0.6 title 'mean'
set title 'depth: switching gain and boundary layer of the best'
set ylabel 'eta [m/s], phi [m]'
plot in using 2:(strcol(1) eq 'depth' ? $5 : 1/0) with linespoints pt 7 ps 0.6 title 'eta_{S-G}', \
     '' using 2:(strcol(1) eq 'depth' ? $6 : 1/0) with linespoints pt 5 ps 0.6 title 'phi_{B-L-T}'
unset multiplot
