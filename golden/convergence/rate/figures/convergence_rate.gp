# convergence_rate.gp, written by triax-report: gnuplot convergence_rate.gp writes convergence_rate.svg and convergence_rate.png here.
set encoding utf8

# The data, one block per series (values gnuplot cannot place left out).
$d0 << EOD
1e-05 1.417057739744014
3e-05 1.4257641470246776
1e-04 1.5048667266804763
3e-04 1.4856205781209708
0.001 1.5437159440254182
EOD
$d1 << EOD
1e-05 -4.427261901486398
3e-05 -4.411060943951969
1e-04 -5.157892646758002
3e-04 -5.134168710128746
0.001 -6.7117770963340835
EOD
$d2 << EOD
1e-05 1.1379254700195098
3e-05 1.1762311527442337
1e-04 1.1848552978424332
3e-04 1.1536068376018844
0.001 1.2050087882765952
EOD
$d3 << EOD
1e-05 -5.61074168985675
3e-05 -5.335587997096008
1e-04 -5.7381947902869985
3e-04 -5.407284175975386
0.001 -5.477539705020201
EOD
$d4 << EOD
3e-05 1.1462014290616773
1e-04 1.3091789723524248
3e-04 1.2814534505028228
0.001 1.257427959546665
EOD
$d5 << EOD
3e-05 -5.7808006662220395
1e-04 -5.616565017304376
3e-04 -7.036429089021931
0.001 -6.3165495769826565
EOD
$d6 << EOD
1e-04 1.1141528285156026
3e-04 1.2234315432539902
0.001 1.3714150373355993
EOD
$d7 << EOD
1e-04 -8.43602744720838
3e-04 -9.174769273460102
0.001 -10.51945616628215
EOD
$d8 << EOD
3e-05 1.1742581753618127
1e-04 1.2519404909974656
3e-04 1.0413875404348012
0.001 1.2860447997359843
EOD
$d9 << EOD
3e-05 -6.419013640821467
1e-04 -6.411650391854942
3e-04 -5.090118199595341
0.001 -7.287502452035223
EOD
$d10 << EOD
1e-04 1.2141338091930718
3e-04 1.232895287899022
0.001 1.2840918632067035
EOD
$d11 << EOD
1e-04 -9.444522939016101
3e-04 -9.740022020664192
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
set xrange [1e-05:0.001]
set ylabel "peak stress ratio"
unset logscale y
set yrange [*:*]
plot $d0 using 1:2 title "f_c = 0%, 10 kPa, 8.04 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#1f77b4', \
  $d2 using 1:2 title "f_c = 0%, 100 kPa, 8.03 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#ff7f0e', \
  $d4 using 1:2 title "f_c = 20%, 10 kPa, 4 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#2ca02c', \
  $d6 using 1:2 title "f_c = 20%, 10 kPa, 7.97 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#d62728', \
  $d8 using 1:2 title "f_c = 20%, 100 kPa, 4 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#9467bd', \
  $d10 using 1:2 title "f_c = 20%, 100 kPa, 7.96 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#8c564b'
# Panel 2 of 2
unset title
set xlabel "inertial number I"
set logscale x
set xrange [1e-05:0.001]
set ylabel "ε_v at the end (%)"
unset logscale y
set yrange [*:*]
plot $d1 using 1:2 title "f_c = 0%, 10 kPa, 8.04 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#1f77b4', \
  $d3 using 1:2 title "f_c = 0%, 100 kPa, 8.03 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#ff7f0e', \
  $d5 using 1:2 title "f_c = 20%, 10 kPa, 4 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#2ca02c', \
  $d7 using 1:2 title "f_c = 20%, 10 kPa, 7.97 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#d62728', \
  $d9 using 1:2 title "f_c = 20%, 100 kPa, 4 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#9467bd', \
  $d11 using 1:2 title "f_c = 20%, 100 kPa, 7.96 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#8c564b'
unset multiplot
unset output

set terminal pngcairo size 1200,870 font "Sans,12" noenhanced
set output "convergence_rate.png"
set multiplot layout 2,1 title "Peak stress ratio against the inertial number"
# Panel 1 of 2
unset title
set xlabel "inertial number I"
set logscale x
set xrange [1e-05:0.001]
set ylabel "peak stress ratio"
unset logscale y
set yrange [*:*]
plot $d0 using 1:2 title "f_c = 0%, 10 kPa, 8.04 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#1f77b4', \
  $d2 using 1:2 title "f_c = 0%, 100 kPa, 8.03 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#ff7f0e', \
  $d4 using 1:2 title "f_c = 20%, 10 kPa, 4 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#2ca02c', \
  $d6 using 1:2 title "f_c = 20%, 10 kPa, 7.97 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#d62728', \
  $d8 using 1:2 title "f_c = 20%, 100 kPa, 4 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#9467bd', \
  $d10 using 1:2 title "f_c = 20%, 100 kPa, 7.96 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#8c564b'
# Panel 2 of 2
unset title
set xlabel "inertial number I"
set logscale x
set xrange [1e-05:0.001]
set ylabel "ε_v at the end (%)"
unset logscale y
set yrange [*:*]
plot $d1 using 1:2 title "f_c = 0%, 10 kPa, 8.04 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#1f77b4', \
  $d3 using 1:2 title "f_c = 0%, 100 kPa, 8.03 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#ff7f0e', \
  $d5 using 1:2 title "f_c = 20%, 10 kPa, 4 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#2ca02c', \
  $d7 using 1:2 title "f_c = 20%, 10 kPa, 7.97 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#d62728', \
  $d9 using 1:2 title "f_c = 20%, 100 kPa, 4 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#9467bd', \
  $d11 using 1:2 title "f_c = 20%, 100 kPa, 7.96 d_max" with linespoints lw 1.5 pt 7 ps 0.8 lc rgb '#8c564b'
unset multiplot
unset output
