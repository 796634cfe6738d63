set terminal pngcairo size 1100,900 font 'Sans,10'
set output 'scheduler_gains.png.tmp.png'
set datafile separator ','
set key noautotitle
set termoption noenhanced
set grid lc rgb '#dddddd'
set xlabel 't (s)'
set multiplot layout 2,1 title 'each scheduler with its own re-tuned parameters, first 2 s'
set key outside right
set ylabel 'lambda_y'
plot '../traces/scheduler_difference.csv' using 't_s':'lambda_y' with lines lw 1.2 lc rgb '#d62728' title 'difference', '../traces/scheduler_fixed_lambda.csv' using 't_s':'lambda_y' with lines lw 1.2 lc rgb '#1f77b4' title 'fixed_lambda', '../traces/scheduler_lowpass.csv' using 't_s':'lambda_y' with lines lw 1.2 lc rgb '#2ca02c' title 'lowpass', '../traces/scheduler_rate_limit.csv' using 't_s':'lambda_y' with lines lw 1.2 lc rgb '#9467bd' title 'rate_limit'
set ylabel 'k_y'
plot '../traces/scheduler_difference.csv' using 't_s':'k_y' with lines lw 1.2 lc rgb '#d62728' title 'difference', '../traces/scheduler_fixed_lambda.csv' using 't_s':'k_y' with lines lw 1.2 lc rgb '#1f77b4' title 'fixed_lambda', '../traces/scheduler_lowpass.csv' using 't_s':'k_y' with lines lw 1.2 lc rgb '#2ca02c' title 'lowpass', '../traces/scheduler_rate_limit.csv' using 't_s':'k_y' with lines lw 1.2 lc rgb '#9467bd' title 'rate_limit'
unset multiplot
unset output
