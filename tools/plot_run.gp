# One closed-loop run, like the seed's Figs. 10-17: horizontal path, heading and depth
# against their references, pitch, rudder and elevator.
# gnuplot -e "in='run.csv'; out='run.png'; title='PID, test case 1'" tools/plot_run.gp
# Reads the auv-sim closed-loop CSV (SI units, radians); plots degrees, metres, seconds.
if (!exists("title")) title = in
set terminal pngcairo size 1500,950 font ",10"
set output out
set datafile separator ','
r2d = 180.0 / pi
set grid
set multiplot layout 2,3 title title
set title 'horizontal path (axes not to scale)'
set xlabel 'east y [m]'; set ylabel 'north x [m]'
set key bottom right box opaque font ',8'
plot in using 3:2 every ::1 with lines lw 1.5 lc rgb '#1f77b4' title 'vehicle'
set key top right nobox noopaque font ',9'
set title 'heading'
set xlabel 't [s]'; set ylabel 'psi [deg]'
plot in using 1:($23*r2d) every ::1 with lines lw 1.5 dt 2 lc rgb '#000000' title 'psi_d', \
     '' using 1:($7*r2d) every ::1 with lines lw 1.5 lc rgb '#d62728' title 'psi'
set title 'depth'
set ylabel 'z [m] (down)'
set yrange [*:*] reverse
plot in using 1:24 every ::1 with lines lw 1.5 dt 2 lc rgb '#000000' title 'z_d', \
     '' using 1:4 every ::1 with lines lw 1.5 lc rgb '#d62728' title 'z'
set yrange [*:*] noreverse
set title 'pitch'
set ylabel 'theta [deg]'
plot in using 1:($25*r2d) every ::1 with lines lw 1 dt 2 lc rgb '#000000' title 'theta_d', \
     '' using 1:($26*r2d) every ::1 with lines lw 1 lc rgb '#2ca02c' title 'theta_{cmd}', \
     '' using 1:($6*r2d) every ::1 with lines lw 1.5 lc rgb '#d62728' title 'theta'
set title 'rudder'
set ylabel 'delta_R [deg]'
set yrange [-21:21]
plot in using 1:($17*r2d) every ::1 with lines lw 1 lc rgb '#1f77b4' title 'command'
set title 'elevator'
set ylabel 'delta_E [deg]'
plot in using 1:($18*r2d) every ::1 with lines lw 1 lc rgb '#1f77b4' title 'command'
unset multiplot
