# gnuplot script written by speedVsError; run `gnuplot periodicWave.gp` in this folder
set terminal pngcairo size 1000,750 noenhanced
set output 'periodicWave.png'
set logscale xy
set grid
set key outside below maxrows 3
set xrange [2.06733:1312.24]
set yrange [0.0102741:0.238311]
set xlabel 'wall time of ispHMudFoam [s]'
set ylabel '1 - amplitude kept per period'
set title 'periodicWave: the flume''s wave as a periodic standing wave: amplitude lost per period over 0-3 s'
$setting0 << EOD
283.445 0.021995
111.868 0.0374551
24.158 0.120547
EOD
$setting1 << EOD
215.055 0.025243
106.725 0.0407784
31.261 0.121565
EOD
$setting2 << EOD
158.968 0.0202538
53.288 0.0317782
13.621 0.0547272
EOD
$setting3 << EOD
223.283 0.0167381
70.665 0.0371639
15.26 0.0766143
EOD
$setting4 << EOD
125.316 0.0204046
29.653 0.0375036
3.101 0.0586808
EOD
$setting5 << EOD
328.06 0.0154111
95.322 0.0332696
16.22 0.135672
EOD
$setting6 << EOD
310.475 0.0194456
120.727 0.0354463
17.81 0.0267547
EOD
$setting7 << EOD
106.639 0.0473227
22.342 0.158874
EOD
$front << EOD
3.101 0.0586808 "maxCo 0.2 dp=0.02"
13.621 0.0547272 "nCorr 0 dp=0.02"
17.81 0.0267547 "wallPressure solved dp=0.02"
125.316 0.0204046 "maxCo 0.2 dp=0.00667"
158.968 0.0202538 "nCorr 0 dp=0.00667"
223.283 0.0167381 "nCorr 1 dp=0.00667"
328.06 0.0154111 "shifting 4 dp=0.00667"
EOD
plot $front using 1:2 with lines lw 2 lc rgb 'black' title 'Pareto front', \
     $front using 1:2:3 with labels offset 1,0.7 left font ',8' notitle, \
     $setting0 using 1:2 with points pt 5 ps 1.3 lc 1 title 'default', \
     $setting1 using 1:2 with points pt 7 ps 1.3 lc 2 title 'BoomerAMG', \
     $setting2 using 1:2 with points pt 9 ps 1.3 lc 3 title 'nCorr 0', \
     $setting3 using 1:2 with points pt 11 ps 1.3 lc 4 title 'nCorr 1', \
     $setting4 using 1:2 with points pt 5 ps 1.3 lc 5 title 'maxCo 0.2', \
     $setting5 using 1:2 with points pt 7 ps 1.3 lc 6 title 'shifting 4', \
     $setting6 using 1:2 with points pt 9 ps 1.3 lc 7 title 'wallPressure solved', \
     $setting7 using 1:2 with points pt 11 ps 1.3 lc 8 title 'pressureGradient symmetric'
