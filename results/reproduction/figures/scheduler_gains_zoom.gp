set terminal pngcairo size 1100,900 font 'Sans,10'
set output 'scheduler_gains_zoom.png.tmp.png'
set datafile separator ','
set key noautotitle
set termoption noenhanced
set grid lc rgb '#dddddd'
set xlabel 't (s)'
set multiplot layout 3,1 title 'FSMC-PSO parameters under each scheduler, 0.690-0.730 s'
set xrange [0.69:0.73]
set key outside right
set ylabel 'lambda_y'
plot '../traces/scheduler_difference_fsmc-pso.csv' using 't_s':'lambda_y' with lines lw 1.2 lc rgb '#d62728' title 'difference', '../traces/scheduler_fixed_lambda_fsmc-pso.csv' using 't_s':'lambda_y' with lines lw 1.2 lc rgb '#1f77b4' title 'fixed_lambda', '../traces/scheduler_lowpass_fsmc-pso.csv' using 't_s':'lambda_y' with lines lw 1.2 lc rgb '#2ca02c' title 'lowpass', '../traces/scheduler_rate_limit_fsmc-pso.csv' using 't_s':'lambda_y' with lines lw 1.2 lc rgb '#9467bd' title 'rate_limit'
set ylabel 'k_y'
plot '../traces/scheduler_difference_fsmc-pso.csv' using 't_s':'k_y' with lines lw 1.2 lc rgb '#d62728' title 'difference', '../traces/scheduler_fixed_lambda_fsmc-pso.csv' using 't_s':'k_y' with lines lw 1.2 lc rgb '#1f77b4' title 'fixed_lambda', '../traces/scheduler_lowpass_fsmc-pso.csv' using 't_s':'k_y' with lines lw 1.2 lc rgb '#2ca02c' title 'lowpass', '../traces/scheduler_rate_limit_fsmc-pso.csv' using 't_s':'k_y' with lines lw 1.2 lc rgb '#9467bd' title 'rate_limit'
set ylabel 's_y'
plot '../traces/scheduler_difference_fsmc-pso.csv' using 't_s':'s_y' with lines lw 1.2 lc rgb '#d62728' title 'difference', '../traces/scheduler_fixed_lambda_fsmc-pso.csv' using 't_s':'s_y' with lines lw 1.2 lc rgb '#1f77b4' title 'fixed_lambda', '../traces/scheduler_lowpass_fsmc-pso.csv' using 't_s':'s_y' with lines lw 1.2 lc rgb '#2ca02c' title 'lowpass', '../traces/scheduler_rate_limit_fsmc-pso.csv' using 't_s':'s_y' with lines lw 1.2 lc rgb '#9467bd' title 'rate_limit'
unset multiplot
unset output
