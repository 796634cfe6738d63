set terminal pngcairo size 1000,600 font 'Sans,10'
set output 'convergence_smc.png.tmp.png'
set datafile separator ','
set key noautotitle
set termoption noenhanced
set logscale xy
set grid
set key outside right top
set title 'SMC: best-so-far O vs evaluations (median, IQR band over seeds)'
set xlabel 'objective evaluations'
set ylabel 'best-so-far ITAE sum'
plot '../tables/curve_smc_pso.csv' skip 1 using 1:3:4 with filledcurves fs transparent solid 0.12 noborder lc 1 notitle, '../tables/curve_smc_pso.csv' skip 1 using 1:2 with lines lw 2 lc 1 title 'pso', '../tables/curve_smc_random_search.csv' skip 1 using 1:3:4 with filledcurves fs transparent solid 0.12 noborder lc 2 notitle, '../tables/curve_smc_random_search.csv' skip 1 using 1:2 with lines lw 2 lc 2 title 'random_search', '../tables/curve_smc_scipy_differential_evolution.csv' skip 1 using 1:3:4 with filledcurves fs transparent solid 0.12 noborder lc 3 notitle, '../tables/curve_smc_scipy_differential_evolution.csv' skip 1 using 1:2 with lines lw 2 lc 3 title 'scipy:differential_evolution', '../tables/curve_smc_scipy_nelder_mead_restarts.csv' skip 1 using 1:3:4 with filledcurves fs transparent solid 0.12 noborder lc 4 notitle, '../tables/curve_smc_scipy_nelder_mead_restarts.csv' skip 1 using 1:2 with lines lw 2 lc 4 title 'scipy:nelder_mead_restarts', '../tables/curve_smc_optuna_tpe.csv' skip 1 using 1:3:4 with filledcurves fs transparent solid 0.12 noborder lc 5 notitle, '../tables/curve_smc_optuna_tpe.csv' skip 1 using 1:2 with lines lw 2 lc 5 title 'optuna:tpe'
unset output
