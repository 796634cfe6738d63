set terminal pngcairo size 1000,600 font 'Sans,10'
set output 'slice_pid.png.tmp.png'
set datafile separator ','
set key noautotitle
set termoption noenhanced
set grid
set key outside right top
set datafile missing ''
set title 'PID: O along each parameter around the best theta (nlopt:GN_CRS2_LM seed 1)'
set xlabel 'parameter change (%)'
set ylabel 'change of O (%)'
plot '../tables/slice_pid.csv' skip 1 using ($2==0 ? 100*$3 : 1/0):(100*$6) with linespoints pt 7 ps 0.4 lw 1 lc 1 title 'kp_x', '../tables/slice_pid.csv' skip 1 using ($2==1 ? 100*$3 : 1/0):(100*$6) with linespoints pt 7 ps 0.4 lw 1 lc 2 title 'kp_y', '../tables/slice_pid.csv' skip 1 using ($2==2 ? 100*$3 : 1/0):(100*$6) with linespoints pt 7 ps 0.4 lw 1 lc 3 title 'kp_psi', '../tables/slice_pid.csv' skip 1 using ($2==3 ? 100*$3 : 1/0):(100*$6) with linespoints pt 7 ps 0.4 lw 1 lc 4 title 'ki_x', '../tables/slice_pid.csv' skip 1 using ($2==4 ? 100*$3 : 1/0):(100*$6) with linespoints pt 7 ps 0.4 lw 1 lc 5 title 'ki_y', '../tables/slice_pid.csv' skip 1 using ($2==5 ? 100*$3 : 1/0):(100*$6) with linespoints pt 7 ps 0.4 lw 1 lc 6 title 'ki_psi', '../tables/slice_pid.csv' skip 1 using ($2==6 ? 100*$3 : 1/0):(100*$6) with linespoints pt 7 ps 0.4 lw 1 lc 7 title 'kd_x', '../tables/slice_pid.csv' skip 1 using ($2==7 ? 100*$3 : 1/0):(100*$6) with linespoints pt 7 ps 0.4 lw 1 lc 8 title 'kd_y', '../tables/slice_pid.csv' skip 1 using ($2==8 ? 100*$3 : 1/0):(100*$6) with linespoints pt 7 ps 0.4 lw 1 lc 9 title 'kd_psi'
unset output
