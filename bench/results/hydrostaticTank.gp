# gnuplot script written by speedVsError; run `gnuplot hydrostaticTank.gp` in this folder
set terminal pngcairo size 1000,750 noenhanced
set output 'hydrostaticTank.png'
set logscale xy
set grid
set key outside below maxrows 3
set xrange [0.260667:173.116]
set yrange [1.69602e-05:0.00249367]
set xlabel 'wall time of ispHMudFoam [s]'
set ylabel 'pressure L2 error / (rho g H)'
set title 'hydrostaticTank: hydrostatic pressure rho g (eta - z), interior L2 error at t = 1 s'
$setting0 << EOD
36.74 8.28305e-05
8.924 0.000212315
2.492 0.000464673
0.761 0.00166234
EOD
$setting1 << EOD
31.844 8.18734e-05
11.168 0.000212439
4.088 0.000464753
1.539 0.00166245
EOD
$setting2 << EOD
43.279 8.20851e-05
8.933 0.000212316
2.334 0.000464675
0.733 0.00166234
EOD
$setting3 << EOD
31.702 8.34504e-05
8.251 0.000214732
1.891 0.0004659
0.758 0.00165705
EOD
$setting4 << EOD
20.367 3.0885e-05
4.029 8.9917e-05
1.617 0.000305143
0.446 0.0014665
EOD
$setting5 << EOD
32.778 2.54403e-05
6.574 9.70177e-05
1.609 0.000357521
0.472 0.00147246
EOD
$setting6 << EOD
30.909 7.69129e-05
4.65 0.000205869
1.025 0.000421873
0.391 0.00146744
EOD
$front << EOD
0.391 0.00146744 "maxCo 0.2, maxDeltaT 2e-3 dp=0.04"
1.025 0.000421873 "maxCo 0.2, maxDeltaT 2e-3 dp=0.02"
1.609 0.000357521 "nCorr 1 dp=0.02"
1.617 0.000305143 "nCorr 0 dp=0.02"
4.029 8.9917e-05 "nCorr 0 dp=0.01"
20.367 3.0885e-05 "nCorr 0 dp=0.005"
32.778 2.54403e-05 "nCorr 1 dp=0.005"
EOD
plot $front using 1:2 with lines lw 2 lc rgb 'black' title 'Pareto front', \
     $front using 1:2:3 with labels offset 1,0.7 left font ',8' notitle, \
     $setting0 using 1:2 with points pt 5 ps 1.3 lc 1 title 'default', \
     $setting1 using 1:2 with points pt 7 ps 1.3 lc 2 title 'BoomerAMG', \
     $setting2 using 1:2 with points pt 9 ps 1.3 lc 3 title 'p tol 1e-5', \
     $setting3 using 1:2 with points pt 11 ps 1.3 lc 4 title 'pCorr tol 1e-1', \
     $setting4 using 1:2 with points pt 5 ps 1.3 lc 5 title 'nCorr 0', \
     $setting5 using 1:2 with points pt 7 ps 1.3 lc 6 title 'nCorr 1', \
     $setting6 using 1:2 with points pt 9 ps 1.3 lc 7 title 'maxCo 0.2, maxDeltaT 2e-3'
