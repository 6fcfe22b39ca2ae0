# gnuplot script written by speedVsError; run `gnuplot stillWaterMud.gp` in this folder
set terminal pngcairo size 1000,750 noenhanced
set output 'stillWaterMud.png'
set logscale xy
set grid
set key outside below maxrows 3
set xrange [2.316:801.108]
set yrange [3.64368e-06:0.00133321]
set xlabel 'wall time of ispHMudFoam [s]'
set ylabel 'RMS drift [m]'
set title 'stillWaterMud: eq. 44 RMS drift of the surface and interface rows, mean over 0.75-1.5 s'
$setting0 << EOD
106.886 5.46578e-06
24.583 1.2995e-05
5.142 3.77424e-05
EOD
$setting1 << EOD
79.29 5.5973e-06
25.411 1.30925e-05
8.13 3.76766e-05
EOD
$setting2 << EOD
162.289 5.46697e-06
25.806 1.29949e-05
5.276 3.77422e-05
EOD
$setting3 << EOD
153.125 7.07956e-06
31.822 1.43263e-05
5.781 3.88203e-05
EOD
$setting4 << EOD
80.328 0.000888804
15.464 0.000874067
3.474 0.000866314
EOD
$setting5 << EOD
150.18 4.65228e-05
21.321 4.63106e-05
4.319 0.000150405
EOD
$setting6 << EOD
175.45 5.46552e-06
30.33 1.29949e-05
4.811 3.77424e-05
EOD
$setting7 << EOD
200.277 7.20729e-06
32.495 1.40341e-05
5.114 3.35311e-05
EOD
$front << EOD
3.474 0.000866314 "nCorr 0 dp=0.02"
4.319 0.000150405 "nCorr 1 dp=0.02"
4.811 3.77424e-05 "U tol 1e-6 dp=0.02"
5.114 3.35311e-05 "pressureGradient consistent dp=0.02"
24.583 1.2995e-05 "default dp=0.01"
79.29 5.5973e-06 "BoomerAMG dp=0.005"
106.886 5.46578e-06 "default dp=0.005"
EOD
plot $front using 1:2 with lines lw 2 lc rgb 'black' title 'Pareto front', \
     $front using 1:2:3 with labels offset 1,0.7 left font ',8' notitle, \
     $setting0 using 1:2 with points pt 5 ps 1.3 lc 1 title 'default', \
     $setting1 using 1:2 with points pt 7 ps 1.3 lc 2 title 'BoomerAMG', \
     $setting2 using 1:2 with points pt 9 ps 1.3 lc 3 title 'p tol 1e-5', \
     $setting3 using 1:2 with points pt 11 ps 1.3 lc 4 title 'pCorr tol 1e-1', \
     $setting4 using 1:2 with points pt 5 ps 1.3 lc 5 title 'nCorr 0', \
     $setting5 using 1:2 with points pt 7 ps 1.3 lc 6 title 'nCorr 1', \
     $setting6 using 1:2 with points pt 9 ps 1.3 lc 7 title 'U tol 1e-6', \
     $setting7 using 1:2 with points pt 11 ps 1.3 lc 8 title 'pressureGradient consistent'
