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
plot '../tables/ecdf_smc.csv' skip 1 using 1:2 with steps lw 2 lc 1 title 'pso', '../tables/ecdf_smc.csv' skip 1 using 1:3 with steps lw 2 lc 2 title 'random_search', '../tables/ecdf_smc.csv' skip 1 using 1:4 with steps lw 2 lc 3 title 'nlopt:GN_CRS2_LM', '../tables/ecdf_smc.csv' skip 1 using 1:5 with steps lw 2 lc 4 title 'nlopt:GN_DIRECT_L', '../tables/ecdf_smc.csv' skip 1 using 1:6 with steps lw 2 lc 5 title 'nlopt:LN_BOBYQA', '../tables/ecdf_smc.csv' skip 1 using 1:7 with steps lw 2 lc 6 title 'nlopt:LN_SBPLX', '../tables/ecdf_smc.csv' skip 1 using 1:8 with steps lw 2 lc 7 title 'nlopt:LN_NELDERMEAD', '../tables/ecdf_smc.csv' skip 1 using 1:9 with steps lw 2 lc 8 title 'ceres:trust_region_numeric', '../tables/ecdf_smc.csv' skip 1 using 1:10 with steps lw 2 lc 9 title 'pagmo:cmaes', '../tables/ecdf_smc.csv' skip 1 using 1:11 with steps lw 2 lc 10 title 'pagmo:ipop_cmaes', '../tables/ecdf_smc.csv' skip 1 using 1:12 with steps lw 2 lc 11 title 'pagmo:xnes', '../tables/ecdf_smc.csv' skip 1 using 1:13 with steps lw 2 lc 12 title 'pagmo:de', '../tables/ecdf_smc.csv' skip 1 using 1:14 with steps lw 2 lc 13 title 'pagmo:sade', '../tables/ecdf_smc.csv' skip 1 using 1:15 with steps lw 2 lc 14 title 'restart:nlopt:LN_NELDERMEAD', '../tables/ecdf_smc.csv' skip 1 using 1:16 with steps lw 2 lc 15 title 'restart:nlopt:LN_BOBYQA'
unset output
