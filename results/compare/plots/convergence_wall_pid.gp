set terminal pngcairo size 1000,600 font 'Sans,10'
set output 'convergence_wall_pid.png.tmp.png'
set datafile separator ','
set key noautotitle
set termoption noenhanced
set logscale xy
set grid
set key outside right top
set title 'PID: best-so-far O vs wall seconds of the run (median, IQR)'
set xlabel 'wall seconds (1 thread per run; machine shared)'
set ylabel 'best-so-far ITAE sum'
plot '../wall/curve_pid_pso.csv' skip 1 using 1:3:4 with filledcurves fs transparent solid 0.12 noborder lc 1 notitle, '../wall/curve_pid_pso.csv' skip 1 using 1:2 with lines lw 2 lc 1 title 'pso', '../wall/curve_pid_random_search.csv' skip 1 using 1:3:4 with filledcurves fs transparent solid 0.12 noborder lc 2 notitle, '../wall/curve_pid_random_search.csv' skip 1 using 1:2 with lines lw 2 lc 2 title 'random_search', '../wall/curve_pid_nlopt_GN_CRS2_LM.csv' skip 1 using 1:3:4 with filledcurves fs transparent solid 0.12 noborder lc 3 notitle, '../wall/curve_pid_nlopt_GN_CRS2_LM.csv' skip 1 using 1:2 with lines lw 2 lc 3 title 'nlopt:GN_CRS2_LM', '../wall/curve_pid_nlopt_GN_DIRECT_L.csv' skip 1 using 1:3:4 with filledcurves fs transparent solid 0.12 noborder lc 4 notitle, '../wall/curve_pid_nlopt_GN_DIRECT_L.csv' skip 1 using 1:2 with lines lw 2 lc 4 title 'nlopt:GN_DIRECT_L (det.)', '../wall/curve_pid_nlopt_LN_BOBYQA.csv' skip 1 using 1:3:4 with filledcurves fs transparent solid 0.12 noborder lc 5 notitle, '../wall/curve_pid_nlopt_LN_BOBYQA.csv' skip 1 using 1:2 with lines lw 2 lc 5 title 'nlopt:LN_BOBYQA (det.)', '../wall/curve_pid_nlopt_LN_SBPLX.csv' skip 1 using 1:3:4 with filledcurves fs transparent solid 0.12 noborder lc 6 notitle, '../wall/curve_pid_nlopt_LN_SBPLX.csv' skip 1 using 1:2 with lines lw 2 lc 6 title 'nlopt:LN_SBPLX (det.)', '../wall/curve_pid_nlopt_LN_NELDERMEAD.csv' skip 1 using 1:3:4 with filledcurves fs transparent solid 0.12 noborder lc 7 notitle, '../wall/curve_pid_nlopt_LN_NELDERMEAD.csv' skip 1 using 1:2 with lines lw 2 lc 7 title 'nlopt:LN_NELDERMEAD (det.)', '../wall/curve_pid_ceres_trust_region_numeric.csv' skip 1 using 1:3:4 with filledcurves fs transparent solid 0.12 noborder lc 8 notitle, '../wall/curve_pid_ceres_trust_region_numeric.csv' skip 1 using 1:2 with lines lw 2 lc 8 title 'ceres:trust_region_numeric (det.)'
unset output
