# gnuplot script written by speedVsError; run `gnuplot hydrostaticTank.gp` in this folder
set terminal pngcairo size 1000,750 noenhanced
set output 'hydrostaticTank.png'
set logscale xy
set grid
set key outside below maxrows 3
set xrange [0.098:140.804]
set yrange [2.47868e-05:0.00220867]
set xlabel 'wall time of ispHMudFoam [s]'
set ylabel 'pressure L2 error / (rho g H)'
set title 'hydrostaticTank: hydrostatic pressure rho g (eta - z), interior L2 error at t = 1 s'
$setting0 << EOD
32.022 3.73007e-05
3.883 5.67875e-05
1.554 0.00015817
0.276 0.00045941
EOD
$setting1 << EOD
25.219 3.71802e-05
5.867 5.34882e-05
2.609 0.000157601
0.788 0.000460628
EOD
$setting2 << EOD
28.961 3.72331e-05
3.776 5.41887e-05
1.41 0.000158176
0.295 0.00045942
EOD
$setting3 << EOD
35.201 3.90614e-05
3.992 5.97329e-05
1.105 0.000164596
0.274 0.000454742
EOD
$setting4 << EOD
16.398 0.000436497
2.753 0.00051992
0.755 0.000686588
0.176 0.00147245
EOD
$setting5 << EOD
25.634 5.62975e-05
3.958 0.000105549
0.627 0.000271977
0.217 0.000725659
EOD
$setting6 << EOD
22.361 0.000138912
3.095 0.000124635
0.489 0.000192144
0.147 0.000461311
EOD
$front << EOD
0.147 0.000461311 "maxCo 0.2, maxDeltaT 2e-3 dp=0.04"
0.274 0.000454742 "pCorr tol 1e-1 dp=0.04"
0.489 0.000192144 "maxCo 0.2, maxDeltaT 2e-3 dp=0.02"
1.105 0.000164596 "pCorr tol 1e-1 dp=0.02"
1.41 0.000158176 "p tol 1e-5 dp=0.02"
2.609 0.000157601 "BoomerAMG dp=0.02"
3.095 0.000124635 "maxCo 0.2, maxDeltaT 2e-3 dp=0.01"
3.776 5.41887e-05 "p tol 1e-5 dp=0.01"
5.867 5.34882e-05 "BoomerAMG dp=0.01"
25.219 3.71802e-05 "BoomerAMG dp=0.005"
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
