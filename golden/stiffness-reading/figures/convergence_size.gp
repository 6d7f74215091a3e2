# convergence_size.gp, written by triax-report: gnuplot convergence_size.gp writes convergence_size.svg and convergence_size.png here.
set encoding utf8

# The data, one block per series (values gnuplot cannot place left out).
$d0 << EOD
8.019700078980689 1.1087229421626765 0.06696184422364326
14.913051523712362 1.1336588415077533 0.02198734814368382
EOD
$d1 << EOD
8.022124059109638 0.9986022453933433 0.03852342733131337
14.917328908266564 1.1333729895229878 0.05428040429580801
EOD
$d2 << EOD
8.009845430322008 1.0075031711088276 0.03572097352094307
14.922749636536269 1.1564210577574972 0.031389786404385445
EOD

# Every text is printed as written (noenhanced terminals: f_c is not a subscript).
set key outside right top vertical
set grid back lt 1 lc rgb '#d9d9d9'
set lmargin 12
set rmargin 50

set terminal svg size 900,650 dynamic font "Sans,12" noenhanced
set output "convergence_size.svg"
# Panel 1 of 1
set title "Peak stress ratio against the cell size"
set xlabel "cell size / d_max"
unset logscale x
set xrange [7.009845430322008:15.922749636536269]
set ylabel "peak stress ratio"
unset logscale y
set yrange [*:*]
plot $d0 using 1:2:3 title "f_c = 0%, 100 kPa, I = 0.0001" with yerrorbars pt 7 ps 0.8 lc rgb '#1f77b4', \
  $d1 using 1:2:3 title "f_c = 0%, 100 kPa, stiffness ball_property, k0 800 MPa, I = 0.0001" with yerrorbars pt 7 ps 0.8 lc rgb '#ff7f0e', \
  $d2 using 1:2:3 title "f_c = 0%, 100 kPa, stiffness contact_property, I = 0.0001" with yerrorbars pt 7 ps 0.8 lc rgb '#2ca02c'
unset output

set terminal pngcairo size 1200,870 font "Sans,12" noenhanced
set output "convergence_size.png"
# Panel 1 of 1
set title "Peak stress ratio against the cell size"
set xlabel "cell size / d_max"
unset logscale x
set xrange [7.009845430322008:15.922749636536269]
set ylabel "peak stress ratio"
unset logscale y
set yrange [*:*]
plot $d0 using 1:2:3 title "f_c = 0%, 100 kPa, I = 0.0001" with yerrorbars pt 7 ps 0.8 lc rgb '#1f77b4', \
  $d1 using 1:2:3 title "f_c = 0%, 100 kPa, stiffness ball_property, k0 800 MPa, I = 0.0001" with yerrorbars pt 7 ps 0.8 lc rgb '#ff7f0e', \
  $d2 using 1:2:3 title "f_c = 0%, 100 kPa, stiffness contact_property, I = 0.0001" with yerrorbars pt 7 ps 0.8 lc rgb '#2ca02c'
unset output
