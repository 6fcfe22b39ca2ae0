# gnuplot script written by speedVsError; run `gnuplot taylorGreen.gp` in this folder
set terminal pngcairo size 1000,750 noenhanced
set output 'taylorGreen.png'
set logscale xy
set grid
set key outside below maxrows 3
set xrange [0.522667:265.464]
set yrange [0.000359978:0.0650698]
set xlabel 'wall time of ispHMudFoam [s]'
set ylabel '|decay rate / exact - 1|'
set title 'taylorGreen: Taylor-Green vortex, Re = 100: energy decay rate against 4 nu k^2 over 0-1 s'
$setting0 << EOD
16.668 0.00657327
13.815 0.00557668
6.93 0.00630127
3.952 0.0171863
EOD
$setting1 << EOD
25.191 0.00705405
2.293 0.0168134
EOD
$setting2 << EOD
27.9 0.00705739
17.077 0.00299741
6.872 0.00578758
3.167 0.0166937
EOD
$setting3 << EOD
31.915 0.0036241
13.035 0.0053339
6.046 0.00622394
2.647 0.0130946
EOD
$setting4 << EOD
60.884 0.00868864
25.23 0.00622123
9.941 0.0060476
3.607 0.016234
EOD
$setting5 << EOD
31.618 0.0135918
5.306 0.0294934
2.415 0.030942
0.784 0.0433799
EOD
$setting6 << EOD
66.366 0.000539966
19.509 0.00193242
6.879 0.013264
1.818 0.00897233
EOD
$front << EOD
0.784 0.0433799 "maxCo 0.2 dp=0.05"
1.818 0.00897233 "maxCo 0.05 dp=0.05"
6.046 0.00622394 "nCorr 0 dp=0.0333"
6.872 0.00578758 "p tol 1e-6 dp=0.0333"
13.035 0.0053339 "nCorr 0 dp=0.025"
17.077 0.00299741 "p tol 1e-6 dp=0.025"
19.509 0.00193242 "maxCo 0.05 dp=0.025"
66.366 0.000539966 "maxCo 0.05 dp=0.0167"
EOD
plot $front using 1:2 with lines lw 2 lc rgb 'black' title 'Pareto front', \
     $front using 1:2:3 with labels offset 1,0.7 left font ',8' notitle, \
     $setting0 using 1:2 with points pt 5 ps 1.3 lc 1 title 'default', \
     $setting1 using 1:2 with points pt 7 ps 1.3 lc 2 title 'BiCGSTAB+Jacobi', \
     $setting2 using 1:2 with points pt 9 ps 1.3 lc 3 title 'p tol 1e-6', \
     $setting3 using 1:2 with points pt 11 ps 1.3 lc 4 title 'nCorr 0', \
     $setting4 using 1:2 with points pt 5 ps 1.3 lc 5 title 'nCorr 3', \
     $setting5 using 1:2 with points pt 7 ps 1.3 lc 6 title 'maxCo 0.2', \
     $setting6 using 1:2 with points pt 9 ps 1.3 lc 7 title 'maxCo 0.05'
