set terminal pngcairo size 1000,600 font 'Sans,10'
set output 'slice_smc.png.tmp.png'
set datafile separator ','
set key noautotitle
set termoption noenhanced
set grid
set key outside right top
set datafile missing ''
set title 'SMC: O along each parameter around the best theta (optuna:tpe seed 3)'
set xlabel 'parameter change (%)'
set ylabel 'change of O (%)'
plot '../tables/slice_smc.csv' skip 1 using ($2==0 ? 100*$3 : 1/0):(100*$6) with linespoints pt 7 ps 0.4 lw 1 lc 1 title 'lambda_x', '../tables/slice_smc.csv' skip 1 using ($2==1 ? 100*$3 : 1/0):(100*$6) with linespoints pt 7 ps 0.4 lw 1 lc 2 title 'lambda_y', '../tables/slice_smc.csv' skip 1 using ($2==2 ? 100*$3 : 1/0):(100*$6) with linespoints pt 7 ps 0.4 lw 1 lc 3 title 'lambda_psi', '../tables/slice_smc.csv' skip 1 using ($2==3 ? 100*$3 : 1/0):(100*$6) with linespoints pt 7 ps 0.4 lw 1 lc 4 title 'k_x', '../tables/slice_smc.csv' skip 1 using ($2==4 ? 100*$3 : 1/0):(100*$6) with linespoints pt 7 ps 0.4 lw 1 lc 5 title 'k_y', '../tables/slice_smc.csv' skip 1 using ($2==5 ? 100*$3 : 1/0):(100*$6) with linespoints pt 7 ps 0.4 lw 1 lc 6 title 'k_psi'
unset output
