set terminal pngcairo size 1000,560 font 'Sans,10'
set output 'thrust_envelope.png.tmp.png'
set datafile separator ','
set key noautotitle
set termoption noenhanced
set grid ytics lc rgb '#dddddd'
set key autotitle columnhead
set key top left
set style fill solid 0.85 border rgb '#444444'
set boxwidth 0.38
set logscale y
set ylabel 'ITAE sum'
set xtics rotate by -25 font ',9'
set offsets 0.5, 0.5, 0, 0
set title 'ITAE sum of each controller without and with the thrust envelope'
plot '../thrust_envelope.csv' using ($0-0.2):(column('itae_sum_unlimited')):xtic(1) with boxes lc rgb '#9ecae1' title 'unlimited thrust (paper scenario)', '' using ($0+0.2):(column('itae_sum')) with boxes lc rgb '#d62728' title 'under the thrust envelope'
unset output
