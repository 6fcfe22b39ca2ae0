# gnuplot script written by speedVsError; run `gnuplot damBreak.gp` in this folder
set terminal pngcairo size 1000,750 noenhanced
set output 'damBreak.png'
set logscale xy
set grid
set key outside below maxrows 3
set xrange [0.944667:334.38]
set yrange [0.0421325:0.194513]
set xlabel 'wall time of ispHMudFoam [s]'
set ylabel 'mean |front / measured - 1|'
set title 'damBreak: dam break surge front against Martin & Moyce (1952), 0.83 <= T <= 2.5'
$setting0 << EOD
75.782 0.124982
34.009 0.114424
7.463 0.0910911
2.757 0.0660847
EOD
$setting1 << EOD
77.371 0.123383
43.533 0.112437
11.058 0.0901324
5.3 0.0655637
EOD
$setting2 << EOD
66.954 0.123365
25.942 0.113284
8.511 0.0908114
3.578 0.0660206
EOD
$setting3 << EOD
77.139 0.125491
24.162 0.11536
6.499 0.0894999
2.383 0.0631987
EOD
$setting4 << EOD
71.322 0.129675
21.613 0.12338
4.815 0.104033
2.781 0.0886953
EOD
$setting5 << EOD
83.595 0.127099
22.949 0.113359
8.081 0.100225
2.668 0.0873977
EOD
$setting6 << EOD
26.611 0.116821
4.057 0.0791279
1.417 0.0722767
EOD
$front << EOD
1.417 0.0722767 "maxCo 0.2 dp=0.00973"
2.383 0.0631987 "pCorr tol 1e-1 dp=0.00973"
EOD
plot $front using 1:2 with lines lw 2 lc rgb 'black' title 'Pareto front', \
     $front using 1:2:3 with labels offset 1,0.7 left font ',8' notitle, \
     $setting0 using 1:2 with points pt 5 ps 1.3 lc 1 title 'default', \
     $setting1 using 1:2 with points pt 7 ps 1.3 lc 2 title 'BoomerAMG', \
     $setting2 using 1:2 with points pt 9 ps 1.3 lc 3 title 'p tol 1e-5', \
     $setting3 using 1:2 with points pt 11 ps 1.3 lc 4 title 'pCorr tol 1e-1', \
     $setting4 using 1:2 with points pt 5 ps 1.3 lc 5 title 'nCorr 0', \
     $setting5 using 1:2 with points pt 7 ps 1.3 lc 6 title 'nCorr 1', \
     $setting6 using 1:2 with points pt 9 ps 1.3 lc 7 title 'maxCo 0.2'
