# gnuplot script written by speedVsError; run `gnuplot taylorGreen.gp` in this folder
set terminal pngcairo size 1000,750 noenhanced
set output 'taylorGreen.png'
set logscale xy
set grid
set key outside below maxrows 3
set xrange [0.18:80.704]
set yrange [0.000428243:0.163154]
set xlabel 'wall time of ispHMudFoam [s]'
set ylabel '|decay rate / exact - 1|'
set title 'taylorGreen: Taylor-Green vortex, Re = 100: energy decay rate against 4 nu k^2 over 0-1 s'
$setting0 << EOD
14.646 0.00418961
4.729 0.00961826
2.508 0.00900758
1.417 0.0311492
EOD
$setting1 << EOD
17.414 0.00412039
7.495 0.00987622
4.512 0.011265
2.44 0.0309838
EOD
$setting2 << EOD
11.255 0.00431978
3.971 0.0087922
2.196 0.012562
1.224 0.0310662
EOD
$setting3 << EOD
8.993 0.00478397
3.527 0.0123276
1.96 0.0136239
1.129 0.02792
EOD
$setting4 << EOD
19.007 0.00405429
6.791 0.0117695
3.471 0.0105304
1.434 0.0323518
EOD
$setting5 << EOD
8.877 0.000642365
2.011 0.108769
0.825 0.0211049
0.27 0.0077148
EOD
$setting6 << EOD
20.176 0.0104017
5.394 0.0116998
2.201 0.0145997
0.834 0.0240673
EOD
$setting7 << EOD
2.975 0.0117939
1.073 0.0312819
EOD
$front << EOD
0.27 0.0077148 "maxCo 0.2 dp=0.05"
8.877 0.000642365 "maxCo 0.2 dp=0.0167"
EOD
plot $front using 1:2 with lines lw 2 lc rgb 'black' title 'Pareto front', \
     $front using 1:2:3 with labels offset 1,0.7 left font ',8' notitle, \
     $setting0 using 1:2 with points pt 5 ps 1.3 lc 1 title 'default', \
     $setting1 using 1:2 with points pt 7 ps 1.3 lc 2 title 'BoomerAMG', \
     $setting2 using 1:2 with points pt 9 ps 1.3 lc 3 title 'p tol 1e-6', \
     $setting3 using 1:2 with points pt 11 ps 1.3 lc 4 title 'nCorr 0', \
     $setting4 using 1:2 with points pt 5 ps 1.3 lc 5 title 'nCorr 3', \
     $setting5 using 1:2 with points pt 7 ps 1.3 lc 6 title 'maxCo 0.2', \
     $setting6 using 1:2 with points pt 9 ps 1.3 lc 7 title 'maxCo 0.05', \
     $setting7 using 1:2 with points pt 11 ps 1.3 lc 8 title 'BiCGSTAB+Jacobi'
