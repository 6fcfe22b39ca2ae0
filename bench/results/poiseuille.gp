# gnuplot script written by speedVsError; run `gnuplot poiseuille.gp` in this folder
set terminal pngcairo size 1000,750 noenhanced
set output 'poiseuille.png'
set logscale xy
set grid
set key outside below maxrows 3
set xrange [0.0513333:64.684]
set yrange [6.54146e-05:0.00387993]
set xlabel 'wall time of ispHMudFoam [s]'
set ylabel 'max |u - u_exact| / 1.25e-5 m/s'
set title 'poiseuille: Morris et al. (1997) start-up flow, L-inf error of u at t = 0.1125 s'
$setting0 << EOD
8.518 9.81219e-05
2.317 0.000208946
0.78 0.000630063
0.484 0.00258662
EOD
$setting1 << EOD
16.171 9.81219e-05
5.036 0.000208946
2.121 0.000630063
1.652 0.00258662
EOD
$setting2 << EOD
8.11 9.81219e-05
2.237 0.000208946
0.747 0.000630063
0.506 0.00258662
EOD
$setting3 << EOD
6.832 9.81219e-05
1.934 0.000208946
0.666 0.000630063
0.398 0.00258662
EOD
$setting4 << EOD
12.076 9.81219e-05
3.191 0.000208946
1.047 0.000630063
0.722 0.00258662
EOD
$setting5 << EOD
4.128 0.000102188
1.149 0.000222653
0.184 0.00080435
0.077 0.00245095
EOD
$front << EOD
0.077 0.00245095 "viscousNumber 0.2 dp=0.0001"
0.184 0.00080435 "viscousNumber 0.2 dp=5e-05"
0.666 0.000630063 "nCorr 0 dp=5e-05"
1.149 0.000222653 "viscousNumber 0.2 dp=2.5e-05"
1.934 0.000208946 "nCorr 0 dp=2.5e-05"
4.128 0.000102188 "viscousNumber 0.2 dp=1.67e-05"
6.832 9.81219e-05 "nCorr 0 dp=1.67e-05"
EOD
plot $front using 1:2 with lines lw 2 lc rgb 'black' title 'Pareto front', \
     $front using 1:2:3 with labels offset 1,0.7 left font ',8' notitle, \
     $setting0 using 1:2 with points pt 5 ps 1.3 lc 1 title 'default', \
     $setting1 using 1:2 with points pt 7 ps 1.3 lc 2 title 'BoomerAMG', \
     $setting2 using 1:2 with points pt 9 ps 1.3 lc 3 title 'p tol 1e-6', \
     $setting3 using 1:2 with points pt 11 ps 1.3 lc 4 title 'nCorr 0', \
     $setting4 using 1:2 with points pt 5 ps 1.3 lc 5 title 'nCorr 3', \
     $setting5 using 1:2 with points pt 7 ps 1.3 lc 6 title 'viscousNumber 0.2'
