# gnuplot script written by speedVsError; run `gnuplot hydrostaticTank.gp` in this folder
set terminal pngcairo size 1000,750 noenhanced
set output 'hydrostaticTank.png'
set logscale xy
set grid
set key outside below maxrows 3
set xrange [0.295333:97.9]
set yrange [3.60825e-05:0.00223833]
set xlabel 'wall time of ispHMudFoam [s]'
set ylabel 'pressure L2 error / (rho g H)'
set title 'hydrostaticTank: hydrostatic pressure rho g (eta - z), interior L2 error at t = 1 s'
$setting0 << EOD
22.549 0.000187905
16.636 0.00010755
2.421 0.000186406
0.661 0.000522713
EOD
$setting1 << EOD
17.212 0.000187884
17.713 0.000106944
4.604 0.000185386
1.954 0.00052361
EOD
$setting2 << EOD
18.649 0.000187038
12.418 0.000107555
2.463 0.000186409
0.66 0.000522723
EOD
$setting3 << EOD
24.475 0.000238029
13.985 0.000119004
2.149 0.000190321
0.76 0.000524142
EOD
$setting4 << EOD
8.209 0.00137796
6.947 0.000504652
1.41 0.000676907
0.443 0.00149222
EOD
$setting5 << EOD
14.854 5.41238e-05
10.965 0.000116708
1.758 0.000278011
0.852 0.000762312
EOD
$setting6 << EOD
7.558 0.000450804
1.176 0.00033103
0.467 0.000640006
EOD
$front << EOD
0.443 0.00149222 "nCorr 0 dp=0.04"
0.467 0.000640006 "maxCo 0.2, maxDeltaT 2e-3 dp=0.04"
0.66 0.000522723 "p tol 1e-5 dp=0.04"
1.176 0.00033103 "maxCo 0.2, maxDeltaT 2e-3 dp=0.02"
1.758 0.000278011 "nCorr 1 dp=0.02"
2.149 0.000190321 "pCorr tol 1e-1 dp=0.02"
2.421 0.000186406 "default dp=0.02"
4.604 0.000185386 "BoomerAMG dp=0.02"
10.965 0.000116708 "nCorr 1 dp=0.01"
12.418 0.000107555 "p tol 1e-5 dp=0.01"
14.854 5.41238e-05 "nCorr 1 dp=0.005"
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
