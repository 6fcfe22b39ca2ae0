# gnuplot script written by speedVsError; run `gnuplot periodicWave.gp` in this folder
set terminal pngcairo size 1000,750 noenhanced
set output 'periodicWave.png'
set logscale xy
set grid
set key outside below maxrows 3
set xrange [1.234:1669.87]
set yrange [0.0180481:0.356005]
set xlabel 'wall time of ispHMudFoam [s]'
set ylabel '1 - amplitude kept per period'
set title 'periodicWave: the flume''s wave as a periodic standing wave: amplitude lost per period over 0-3 s'
$setting0 << EOD
417.467 0.0427876
103.252 0.0834943
15.771 0.123237
EOD
$setting1 << EOD
360.714 0.0494206
102.702 0.0703515
22.287 0.12257
EOD
$setting2 << EOD
259.423 0.0626535
67.429 0.035806
9.921 0.0845526
EOD
$setting3 << EOD
273.395 0.0270722
74.372 0.0855147
12.133 0.0942286
EOD
$setting4 << EOD
348.267 0.0392178
95.551 0.0641557
17.178 0.16108
EOD
$setting5 << EOD
21.436 0.154851
1.851 0.237337
EOD
$setting6 << EOD
78.237 0.105376
14.462 0.189685
EOD
$front << EOD
1.851 0.237337 "maxCo 0.2 dp=0.02"
9.921 0.0845526 "nCorr 0 dp=0.02"
67.429 0.035806 "nCorr 0 dp=0.01"
273.395 0.0270722 "nCorr 1 dp=0.00667"
EOD
plot $front using 1:2 with lines lw 2 lc rgb 'black' title 'Pareto front', \
     $front using 1:2:3 with labels offset 1,0.7 left font ',8' notitle, \
     $setting0 using 1:2 with points pt 5 ps 1.3 lc 1 title 'default', \
     $setting1 using 1:2 with points pt 7 ps 1.3 lc 2 title 'BoomerAMG', \
     $setting2 using 1:2 with points pt 9 ps 1.3 lc 3 title 'nCorr 0', \
     $setting3 using 1:2 with points pt 11 ps 1.3 lc 4 title 'nCorr 1', \
     $setting4 using 1:2 with points pt 5 ps 1.3 lc 5 title 'shifting 4', \
     $setting5 using 1:2 with points pt 7 ps 1.3 lc 6 title 'maxCo 0.2', \
     $setting6 using 1:2 with points pt 9 ps 1.3 lc 7 title 'pressureGradient symmetric'
