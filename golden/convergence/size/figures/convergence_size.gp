# convergence_size.gp, written by triax-report: gnuplot convergence_size.gp writes convergence_size.svg and convergence_size.png here.
set encoding utf8

# The data, one block per series (values gnuplot cannot place left out).
$d0 << EOD
4.075551770452699 0.9784685552574889 0.18773064138303774
6.046062505991838 0.937039896466307 0.04052789961234357
8.019700078980689 1.1087229421626765 0.06696184422364326
10.960873387974791 1.0819884652977148 0.040668601862312054
14.913051523712362 1.1336588415077533 0.02198734814368382
EOD
$d1 << EOD
4.075551770452699 1.0069542815951877 0.16057354421609102
6.046062505991838 1.0278372774584188 0.020961559904372304
8.019700078980689 1.1525592431361626 0.047902455090747524
10.960873387974791 1.1582612727709198 0.041178973233033024
14.913051523712362 1.2237146715199088 0.012279195078366625
EOD
$d2 << EOD
4.005712760034963 1.155369919680271 0.12380061414804777
5.980277715469202 1.197950360563181 0.04178603676952362
7.953326907184551 1.278572637540402 0.058306042365919984
EOD

# Every text is printed as written (noenhanced terminals: f_c is not a subscript).
set key outside right top vertical
set grid back lt 1 lc rgb '#d9d9d9'
set lmargin 12
set rmargin 40

set terminal svg size 900,650 dynamic font "Sans,12" noenhanced
set output "convergence_size.svg"
# Panel 1 of 1
set title "Peak stress ratio against the cell size"
set xlabel "cell size / d_max"
unset logscale x
set xrange [4:16]
set ylabel "peak stress ratio"
unset logscale y
set yrange [*:*]
plot $d0 using 1:2:3 title "f_c = 0%, 100 kPa, I = 0.0001" with yerrorbars pt 7 ps 0.8 lc rgb '#1f77b4', \
  $d1 using 1:2:3 title "f_c = 0%, 100 kPa, I = 0.001" with yerrorbars pt 7 ps 0.8 lc rgb '#ff7f0e', \
  $d2 using 1:2:3 title "f_c = 20%, 100 kPa, I = 0.0001" with yerrorbars pt 7 ps 0.8 lc rgb '#2ca02c'
unset output

set terminal pngcairo size 1200,870 font "Sans,12" noenhanced
set output "convergence_size.png"
# Panel 1 of 1
set title "Peak stress ratio against the cell size"
set xlabel "cell size / d_max"
unset logscale x
set xrange [4:16]
set ylabel "peak stress ratio"
unset logscale y
set yrange [*:*]
plot $d0 using 1:2:3 title "f_c = 0%, 100 kPa, I = 0.0001" with yerrorbars pt 7 ps 0.8 lc rgb '#1f77b4', \
  $d1 using 1:2:3 title "f_c = 0%, 100 kPa, I = 0.001" with yerrorbars pt 7 ps 0.8 lc rgb '#ff7f0e', \
  $d2 using 1:2:3 title "f_c = 20%, 100 kPa, I = 0.0001" with yerrorbars pt 7 ps 0.8 lc rgb '#2ca02c'
unset output
