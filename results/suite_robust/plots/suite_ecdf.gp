set terminal pngcairo size 900,560 font 'Sans,10'
set output 'suite_ecdf.png.tmp.png'
set datafile separator ','
set key noautotitle
set termoption noenhanced
set logscale x
set grid
set key outside right top
set yrange [0:1]
set title 'suite robust (instance 1): runtime ECDF over (problem, target f_ref(1+eps), run)'
set xlabel 'objective evaluations'
set ylabel 'fraction of triples reached'
plot '../tables/suite_ecdf.csv' using 1:2 with steps lw 2 title 'pso', '../tables/suite_ecdf.csv' using 1:3 with steps lw 2 title 'random_search', '../tables/suite_ecdf.csv' using 1:4 with steps lw 2 title 'nlopt:GN_CRS2_LM', '../tables/suite_ecdf.csv' using 1:5 with steps lw 2 title 'nlopt:GN_DIRECT_L', '../tables/suite_ecdf.csv' using 1:6 with steps lw 2 title 'nlopt:LN_BOBYQA', '../tables/suite_ecdf.csv' using 1:7 with steps lw 2 title 'nlopt:LN_SBPLX', '../tables/suite_ecdf.csv' using 1:8 with steps lw 2 title 'nlopt:LN_NELDERMEAD', '../tables/suite_ecdf.csv' using 1:9 with steps lw 2 title 'ceres:trust_region_numeric', '../tables/suite_ecdf.csv' using 1:10 with steps lw 2 title 'pagmo:cmaes', '../tables/suite_ecdf.csv' using 1:11 with steps lw 2 title 'pagmo:ipop_cmaes', '../tables/suite_ecdf.csv' using 1:12 with steps lw 2 title 'pagmo:xnes', '../tables/suite_ecdf.csv' using 1:13 with steps lw 2 title 'pagmo:de', '../tables/suite_ecdf.csv' using 1:14 with steps lw 2 title 'pagmo:sade', '../tables/suite_ecdf.csv' using 1:15 with steps lw 2 title 'restart:nlopt:LN_NELDERMEAD', '../tables/suite_ecdf.csv' using 1:16 with steps lw 2 title 'restart:nlopt:LN_BOBYQA'

unset output
