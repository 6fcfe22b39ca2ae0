# gnuplot script written by speedVsError; run `gnuplot taylorGreen.gp` in this folder
set terminal pngcairo size 1000,750 noenhanced
set output 'taylorGreen.png'
set logscale xy
set grid
set key outside below maxrows 3
set xrange [0.147333:156.536]
set yrange [0.000832604:0.0547433]
set xlabel 'wall time of ispHMudFoam [s]'
set ylabel '|decay rate / exact - 1|'
set title 'taylorGreen: Taylor-Green vortex, Re = 100: energy decay rate against 4 nu k^2 over 0-1 s'
$setting0 << EOD
23.101 0.00150732
5.405 0.0131128
4.666 0.0182583
0.993 0.0343884
EOD
$setting1 << EOD
28.893 0.00214739
8.117 0.012794
6.616 0.0189881
2.332 0.0351425
EOD
$setting2 << EOD
18.34 0.00126411
4.949 0.0105086
3.039 0.0191759
1.088 0.0364955
EOD
$setting3 << EOD
15.219 0.00124891
3.748 0.00222475
3.592 0.0175245
0.841 0.0286377
EOD
$setting4 << EOD
32.992 0.00211079
7.714 0.013169
5.121 0.0197321
1.296 0.0313832
EOD
$setting5 << EOD
16.17 0.00328073
2.304 0.00486506
1.422 0.00902557
0.221 0.0113929
EOD
$setting6 << EOD
39.134 0.00997953
5.967 0.00539538
3.784 0.0200902
0.622 0.0246374
EOD
$setting7 << EOD
6.241 0.0184663
1.087 0.0331416
EOD
$front << EOD
0.221 0.0113929 "maxCo 0.2 dp=0.05"
1.422 0.00902557 "maxCo 0.2 dp=0.0333"
2.304 0.00486506 "maxCo 0.2 dp=0.025"
3.748 0.00222475 "nCorr 0 dp=0.025"
15.219 0.00124891 "nCorr 0 dp=0.0167"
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
