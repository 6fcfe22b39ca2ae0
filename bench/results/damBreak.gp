# gnuplot script written by speedVsError; run `gnuplot damBreak.gp` in this folder
set terminal pngcairo size 1000,750 noenhanced
set output 'damBreak.png'
set logscale xy
set grid
set key outside below maxrows 3
set xrange [0.216:99.188]
set yrange [0.0383446:0.188905]
set xlabel 'wall time of ispHMudFoam [s]'
set ylabel 'mean |front / measured - 1|'
set title 'damBreak: dam break surge front against Martin & Moyce (1952), 0.83 <= T <= 2.5'
$setting0 << EOD
6.431 0.122368
2.737 0.111278
1.018 0.0865395
0.518 0.059674
EOD
$setting1 << EOD
6.525 0.123768
3.538 0.110764
1.56 0.0867071
0.941 0.0597494
EOD
$setting2 << EOD
5.985 0.122134
2.786 0.111246
0.994 0.0866576
0.399 0.0594636
EOD
$setting3 << EOD
5.595 0.122139
2.586 0.110725
0.947 0.0865911
0.39 0.0575169
EOD
$setting4 << EOD
4.547 0.125937
1.839 0.116989
0.82 0.0939571
0.324 0.0743649
EOD
$setting5 << EOD
5.287 0.12302
2.639 0.114973
0.91 0.0938898
0.343 0.0734236
EOD
$setting6 << EOD
24.797 0.125301
11.33 0.116572
3.273 0.0933256
1.08 0.0672341
EOD
$setting7 << EOD
10.386 0.121365
5.004 0.114057
1.601 0.0889829
0.548 0.0637212
EOD
$front << EOD
0.324 0.0743649 "nCorr 0 dp=0.00973"
0.343 0.0734236 "nCorr 1 dp=0.00973"
0.39 0.0575169 "pCorr tol 1e-1 dp=0.00973"
EOD
plot $front using 1:2 with lines lw 2 lc rgb 'black' title 'Pareto front', \
     $front using 1:2:3 with labels offset 1,0.7 left font ',8' notitle, \
     $setting0 using 1:2 with points pt 5 ps 1.3 lc 1 title 'default', \
     $setting1 using 1:2 with points pt 7 ps 1.3 lc 2 title 'BoomerAMG', \
     $setting2 using 1:2 with points pt 9 ps 1.3 lc 3 title 'p tol 1e-5', \
     $setting3 using 1:2 with points pt 11 ps 1.3 lc 4 title 'pCorr tol 1e-1', \
     $setting4 using 1:2 with points pt 5 ps 1.3 lc 5 title 'nCorr 0', \
     $setting5 using 1:2 with points pt 7 ps 1.3 lc 6 title 'nCorr 1', \
     $setting6 using 1:2 with points pt 9 ps 1.3 lc 7 title 'maxCo 0.1', \
     $setting7 using 1:2 with points pt 11 ps 1.3 lc 8 title 'maxCo 0.25'
