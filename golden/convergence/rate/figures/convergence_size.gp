# convergence_size.gp, written by triax-report: gnuplot convergence_size.gp writes convergence_size.svg and convergence_size.png here.
set encoding utf8

# The data, one block per series (values gnuplot cannot place left out).
$d0 << EOD
4.002700525766093 1.3091789723524248 0
7.9654491530461895 1.1141528285156026 0
EOD
$d1 << EOD
4.002700525766093 1.2814534505028228 0
7.9654491530461895 1.2234315432539902 0
EOD
$d2 << EOD
4.002700525766093 1.257427959546665 0
7.9654491530461895 1.3714150373355993 0
EOD
$d3 << EOD
3.996862532832588 1.2519404909974656 0
7.958444234820431 1.2141338091930718 0
EOD
$d4 << EOD
3.996862532832588 1.0413875404348012 0
7.958444234820431 1.232895287899022 0
EOD
$d5 << EOD
3.996862532832588 1.2860447997359843 0
7.958444234820431 1.2840918632067035 0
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
set xrange [3.5:8]
set ylabel "peak stress ratio"
unset logscale y
set yrange [*:*]
plot $d0 using 1:2:3 title "f_c = 20%, 10 kPa, I = 0.0001" with yerrorbars pt 7 ps 0.8 lc rgb '#1f77b4', \
  $d1 using 1:2:3 title "f_c = 20%, 10 kPa, I = 0.0003" with yerrorbars pt 7 ps 0.8 lc rgb '#ff7f0e', \
  $d2 using 1:2:3 title "f_c = 20%, 10 kPa, I = 0.001" with yerrorbars pt 7 ps 0.8 lc rgb '#2ca02c', \
  $d3 using 1:2:3 title "f_c = 20%, 100 kPa, I = 0.0001" with yerrorbars pt 7 ps 0.8 lc rgb '#d62728', \
  $d4 using 1:2:3 title "f_c = 20%, 100 kPa, I = 0.0003" with yerrorbars pt 7 ps 0.8 lc rgb '#9467bd', \
  $d5 using 1:2:3 title "f_c = 20%, 100 kPa, I = 0.001" with yerrorbars pt 7 ps 0.8 lc rgb '#8c564b'
unset output

set terminal pngcairo size 1200,870 font "Sans,12" noenhanced
set output "convergence_size.png"
# Panel 1 of 1
set title "Peak stress ratio against the cell size"
set xlabel "cell size / d_max"
unset logscale x
set xrange [3.5:8]
set ylabel "peak stress ratio"
unset logscale y
set yrange [*:*]
plot $d0 using 1:2:3 title "f_c = 20%, 10 kPa, I = 0.0001" with yerrorbars pt 7 ps 0.8 lc rgb '#1f77b4', \
  $d1 using 1:2:3 title "f_c = 20%, 10 kPa, I = 0.0003" with yerrorbars pt 7 ps 0.8 lc rgb '#ff7f0e', \
  $d2 using 1:2:3 title "f_c = 20%, 10 kPa, I = 0.001" with yerrorbars pt 7 ps 0.8 lc rgb '#2ca02c', \
  $d3 using 1:2:3 title "f_c = 20%, 100 kPa, I = 0.0001" with yerrorbars pt 7 ps 0.8 lc rgb '#d62728', \
  $d4 using 1:2:3 title "f_c = 20%, 100 kPa, I = 0.0003" with yerrorbars pt 7 ps 0.8 lc rgb '#9467bd', \
  $d5 using 1:2:3 title "f_c = 20%, 100 kPa, I = 0.001" with yerrorbars pt 7 ps 0.8 lc rgb '#8c564b'
unset output
