set terminal pngcairo size 1280,700 font 'Sans,10'
set output 'front.png.tmp.png'
set datafile separator ','
set key noautotitle
set termoption noenhanced
set title 'smc tuned by nsga2: non-dominated set after 2000 evaluations (seed 1), hypervolume 1.163'
set xlabel 'ITAE_x + ITAE_y + ITAE_ψ (m·s², rad·s²)'
set ylabel 'control effort ∫‖τ‖² dt over the RK4 stages (N²·s)'
set grid
set key outside right top box spacing 1.15
set logscale x
set xrange [0.24010144809880687:11142.531185863645]
set logscale y
set yrange [14421943.797537284:17995858802.706673]
set arrow from first 6.827655378664322, graph 0 to first 6.827655378664322, first 9759046389.023113 nohead dt 2 lc rgb '#555555'
set arrow from graph 0, first 9759046389.023113 to first 6.827655378664322, first 9759046389.023113 nohead dt 2 lc rgb '#555555'
$reference << EOD
6.827655378664322,9759046389.023113
EOD
plot 'trace.csv' skip 1 using 3:4 with points pt 7 ps 0.35 lc rgb '#c0c0c0' title 'every evaluation', \
  'front.csv' skip 1 using 2:3 with linespoints pt 7 ps 0.8 lw 1.5 lc rgb '#1f5fa8' title 'non-dominated set (143 points)', \
  $reference using 1:2 with points pt 3 ps 2 lw 2 lc rgb '#555555' title 'hypervolume reference point (box dashed)', \
  'marks.csv' skip 1 every ::0::0 using 4:5 with points pt 5 ps 2.2 lc rgb '#d62728' title "SMC (Table 3), dominated by the front", \
  'marks.csv' skip 1 every ::1::1 using 4:5 with points pt 7 ps 2.2 lc rgb '#ff7f0e' title "SMC-PSO (Table 3), dominated by the front", \
  'marks.csv' skip 1 every ::2::2 using 4:5 with points pt 9 ps 2.2 lc rgb '#2ca02c' title "STA-PSO (Table 3)", \
  'marks.csv' skip 1 every ::3::3 using 4:5 with points pt 11 ps 2.2 lc rgb '#9467bd' title "FSMC-PSO (reproduction)"

unset output
