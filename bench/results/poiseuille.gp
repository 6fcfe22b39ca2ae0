# gnuplot script written by speedVsError; run `gnuplot poiseuille.gp` in this folder
set terminal pngcairo size 1000,750 noenhanced
set output 'poiseuille.png'
set logscale xy
set grid
set key outside below maxrows 3
set xrange [0.138:62.612]
set yrange [6.54146e-05:0.00387993]
set xlabel 'wall time of ispHMudFoam [s]'
set ylabel 'max |u - u_exact| / 1.25e-5 m/s'
set title 'poiseuille: Morris et al. (1997) start-up flow, L-inf error of u at t = 0.1125 s'
$setting0 << EOD
9.203 9.8122e-05
10.255 0.000208946
1.596 0.000630063
1.166 0.00258662
EOD
$setting1 << EOD
8.354 9.8122e-05
10.946 0.000208946
2.725 0.000630063
1.399 0.00258662
EOD
$setting2 << EOD
8.695 9.8122e-05
8.294 0.000208946
1.735 0.000630063
1.072 0.00258662
EOD
$setting3 << EOD
15.653 9.8122e-05
12.233 0.000208946
2.901 0.000630063
1.344 0.00258662
EOD
$setting4 << EOD
6.543 0.000102188
4.382 0.000222653
0.595 0.00080435
0.207 0.00245095
EOD
$front << EOD
0.207 0.00245095 "viscousNumber 0.2 dp=0.0001"
0.595 0.00080435 "viscousNumber 0.2 dp=5e-05"
1.596 0.000630063 "default dp=5e-05"
4.382 0.000222653 "viscousNumber 0.2 dp=2.5e-05"
6.543 0.000102188 "viscousNumber 0.2 dp=1.67e-05"
8.354 9.8122e-05 "p tol 1e-6 dp=1.67e-05"
EOD
plot $front using 1:2 with lines lw 2 lc rgb 'black' title 'Pareto front', \
     $front using 1:2:3 with labels offset 1,0.7 left font ',8' notitle, \
     $setting0 using 1:2 with points pt 5 ps 1.3 lc 1 title 'default', \
     $setting1 using 1:2 with points pt 7 ps 1.3 lc 2 title 'p tol 1e-6', \
     $setting2 using 1:2 with points pt 9 ps 1.3 lc 3 title 'nCorr 0', \
     $setting3 using 1:2 with points pt 11 ps 1.3 lc 4 title 'nCorr 3', \
     $setting4 using 1:2 with points pt 5 ps 1.3 lc 5 title 'viscousNumber 0.2'
