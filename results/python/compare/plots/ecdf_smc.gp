set terminal pngcairo size 1000,600 font 'Sans,10'
set output 'ecdf_smc.png.tmp.png'
set datafile separator ','
set key noautotitle
set termoption noenhanced
set logscale x
set grid
set key outside right top
set yrange [0:1.02]
set title 'SMC: fixed-target runtime ECDF, targets f*(1+eps), eps = 10 ... 0.001'
set xlabel 'objective evaluations'
set ylabel 'fraction of (run, target) pairs reached'
plot '../tables/ecdf_smc.csv' skip 1 using 1:2 with steps lw 2 lc 1 title 'pso', '../tables/ecdf_smc.csv' skip 1 using 1:3 with steps lw 2 lc 2 title 'random_search', '../tables/ecdf_smc.csv' skip 1 using 1:4 with steps lw 2 lc 3 title 'scipy:differential_evolution', '../tables/ecdf_smc.csv' skip 1 using 1:5 with steps lw 2 lc 4 title 'scipy:nelder_mead_restarts', '../tables/ecdf_smc.csv' skip 1 using 1:6 with steps lw 2 lc 5 title 'optuna:tpe'
unset output
