set terminal pngcairo size 900,560 font 'Sans,10'
set output 'hypervolume.png.tmp.png'
set datafile separator ','
set key noautotitle
set termoption noenhanced
set title 'hypervolume of the non-dominated set of everything evaluated'
set xlabel 'evaluations'
set ylabel 'hypervolume (objectives divided by paper-smc''s values; dimensionless)'
set grid
set key inside right bottom box opaque
set yrange [0:1.3374873778564023]
plot 'hypervolume.csv' skip 1 using 1:2 with linespoints pt 7 ps 0.6 lw 1.5 lc rgb '#1f5fa8' title 'nsga2 (per generation)', \
  0.4081306346222466 with lines dt 2 lw 1.5 lc rgb '#d62728' title 'the paper''s four controllers as one set'

unset output
