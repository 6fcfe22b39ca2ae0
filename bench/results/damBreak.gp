# gnuplot script written by speedVsError; run `gnuplot damBreak.gp` in this folder
set terminal pngcairo size 1000,750 noenhanced
set output 'damBreak.png'
set logscale xy
set grid
set key outside below maxrows 3
set xrange [0.415333:189.688]
set yrange [0.0256502:0.202661]
set xlabel 'wall time of ispHMudFoam [s]'
set ylabel 'mean |front / measured - 1|'
set title 'damBreak: dam break surge front against Martin & Moyce (1952), 0.83 <= T <= 2.5'
$setting0 << EOD
42.006 0.124784
10.693 0.115974
4.203 0.086686
1.096 0.0682016
EOD
$setting1 << EOD
47.422 0.121143
11.683 0.115184
5.954 0.0870035
1.955 0.0634936
EOD
$setting2 << EOD
39.088 0.121291
10.206 0.114403
5.052 0.0863211
1.028 0.0687104
EOD
$setting3 << EOD
37.409 0.124974
8.697 0.11595
4.422 0.0875049
1.045 0.0631501
EOD
$setting4 << EOD
30.25 0.135107
8.868 0.119379
2.746 0.104483
0.815 0.0892917
EOD
$setting5 << EOD
22.116 0.126576
13.51 0.115266
3.13 0.100426
0.939 0.0872594
EOD
$setting6 << EOD
28.919 0.0384753
13.601 0.053972
2.577 0.0832222
0.623 0.0701116
EOD
$front << EOD
0.623 0.0701116 "maxCo 0.2 dp=0.00973"
1.028 0.0687104 "p tol 1e-5 dp=0.00973"
1.045 0.0631501 "pCorr tol 1e-1 dp=0.00973"
13.601 0.053972 "maxCo 0.2 dp=0.00487"
28.919 0.0384753 "maxCo 0.2 dp=0.00365"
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
