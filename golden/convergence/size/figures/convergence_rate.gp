# convergence_rate.gp, written by triax-report: gnuplot convergence_rate.gp writes convergence_rate.svg and convergence_rate.png here.
set encoding utf8

# The data, one block per series (values gnuplot cannot place left out).
$d0 << EOD
1e-04 0.9784685552574889
0.001 1.0069542815951877
EOD
$d1 << EOD
1e-04 -2.515367749625974
0.001 -1.626278758965804
EOD
$d2 << EOD
1e-04 0.937039896466307
0.001 1.0278372774584188
EOD
$d3 << EOD
1e-04 -3.8796424937858487
0.001 -6.082328284918476
EOD
$d4 << EOD
1e-04 1.1087229421626765
0.001 1.1525592431361626
EOD
$d5 << EOD
1e-04 -5.927166971813847
0.001 -6.20405980391469
EOD
$d6 << EOD
1e-04 1.0819884652977148
0.001 1.1582612727709198
EOD
$d7 << EOD
1e-04 -6.905098525969239
0.001 -7.615598542953974
EOD
$d8 << EOD
1e-04 1.1336588415077533
0.001 1.2237146715199088
EOD
$d9 << EOD
1e-04 -7.891169249980097
0.001 -8.404401035570203
EOD
$d10 << EOD
1e-04 1.278572637540402
0.001 1.2840918632067035
EOD
$d11 << EOD
1e-04 -9.646781962325061
0.001 -10.99384522382688
EOD

# Every text is printed as written (noenhanced terminals: f_c is not a subscript).
set key outside right top vertical
set grid back lt 1 lc rgb '#d9d9d9'
set lmargin 12
set rmargin 40

set terminal svg size 900,650 dynamic font "Sans,12" noenhanced
set output "convergence_rate.svg"
set multiplot layout 2,1 title "Peak stress ratio against the inertial number"
# Panel 1 of 2
unset title
set xlabel "inertial number I"
set logscale x
set xrange [1e-04:0.001]
set ylabel "peak stress ratio"
unset logscale y
set yrange [*:*]
plot $d0 using 1:2 title "f_c = 0%, 100 kPa, 4.08 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#1f77b4', \
  $d2 using 1:2 title "f_c = 0%, 100 kPa, 6.05 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#ff7f0e', \
  $d4 using 1:2 title "f_c = 0%, 100 kPa, 8.02 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#2ca02c', \
  $d6 using 1:2 title "f_c = 0%, 100 kPa, 11 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#d62728', \
  $d8 using 1:2 title "f_c = 0%, 100 kPa, 14.9 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#9467bd', \
  $d10 using 1:2 title "f_c = 20%, 100 kPa, 7.95 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#8c564b'
# Panel 2 of 2
unset title
set xlabel "inertial number I"
set logscale x
set xrange [1e-04:0.001]
set ylabel "ε_v at the end (%)"
unset logscale y
set yrange [*:*]
plot $d1 using 1:2 title "f_c = 0%, 100 kPa, 4.08 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#1f77b4', \
  $d3 using 1:2 title "f_c = 0%, 100 kPa, 6.05 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#ff7f0e', \
  $d5 using 1:2 title "f_c = 0%, 100 kPa, 8.02 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#2ca02c', \
  $d7 using 1:2 title "f_c = 0%, 100 kPa, 11 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#d62728', \
  $d9 using 1:2 title "f_c = 0%, 100 kPa, 14.9 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#9467bd', \
  $d11 using 1:2 title "f_c = 20%, 100 kPa, 7.95 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#8c564b'
unset multiplot
unset output

set terminal pngcairo size 1200,870 font "Sans,12" noenhanced
set output "convergence_rate.png"
set multiplot layout 2,1 title "Peak stress ratio against the inertial number"
# Panel 1 of 2
unset title
set xlabel "inertial number I"
set logscale x
set xrange [1e-04:0.001]
set ylabel "peak stress ratio"
unset logscale y
set yrange [*:*]
plot $d0 using 1:2 title "f_c = 0%, 100 kPa, 4.08 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#1f77b4', \
  $d2 using 1:2 title "f_c = 0%, 100 kPa, 6.05 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#ff7f0e', \
  $d4 using 1:2 title "f_c = 0%, 100 kPa, 8.02 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#2ca02c', \
  $d6 using 1:2 title "f_c = 0%, 100 kPa, 11 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#d62728', \
  $d8 using 1:2 title "f_c = 0%, 100 kPa, 14.9 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#9467bd', \
  $d10 using 1:2 title "f_c = 20%, 100 kPa, 7.95 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#8c564b'
# Panel 2 of 2
unset title
set xlabel "inertial number I"
set logscale x
set xrange [1e-04:0.001]
set ylabel "ε_v at the end (%)"
unset logscale y
set yrange [*:*]
plot $d1 using 1:2 title "f_c = 0%, 100 kPa, 4.08 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#1f77b4', \
  $d3 using 1:2 title "f_c = 0%, 100 kPa, 6.05 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#ff7f0e', \
  $d5 using 1:2 title "f_c = 0%, 100 kPa, 8.02 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#2ca02c', \
  $d7 using 1:2 title "f_c = 0%, 100 kPa, 11 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#d62728', \
  $d9 using 1:2 title "f_c = 0%, 100 kPa, 14.9 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#9467bd', \
  $d11 using 1:2 title "f_c = 20%, 100 kPa, 7.95 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#8c564b'
unset multiplot
unset output
