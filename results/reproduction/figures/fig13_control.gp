set terminal pngcairo size 1300,1100 font 'Sans,10'
set output 'fig13_control.png.tmp.png'
set datafile separator ','
set key noautotitle
set termoption noenhanced
set grid lc rgb '#dddddd'
set multiplot layout 4,3 title 'Fig. 13: control signals tau(t_n)'
set key off
set yrange [-3486.87:-740.814]
set title 'SMC (Table 3): tau_1 (N) (peak 4e+03 clipped)'
plot '../traces/paper-smc.csv' using 't_s':'tau_surge_N' with lines lw 1.0 lc rgb '#6f6f6f' dt 1
set yrange [-11202.9:-9326.01]
set title 'SMC (Table 3): tau_2 (N) (peak 2.3e+04 clipped)'
plot '../traces/paper-smc.csv' using 't_s':'tau_sway_N' with lines lw 1.0 lc rgb '#6f6f6f' dt 1
set yrange [-413.218:-115.292]
set title 'SMC (Table 3): tau_3 (N m) (peak 1.4e+03 clipped)'
plot '../traces/paper-smc.csv' using 't_s':'tau_yaw_Nm' with lines lw 1.0 lc rgb '#6f6f6f' dt 1
set yrange [-5511.76:-5015.58]
set title 'SMC-PSO (ours): tau_1 (N) (peak 7.6e+03 clipped)'
plot '../traces/smc-pso.csv' using 't_s':'tau_surge_N' with lines lw 1.0 lc rgb '#1f77b4' dt 1
set yrange [-18247.8:-16705.4]
set title 'SMC-PSO (ours): tau_2 (N) (peak 3.2e+04 clipped)'
plot '../traces/smc-pso.csv' using 't_s':'tau_sway_N' with lines lw 1.0 lc rgb '#1f77b4' dt 1
set yrange [-108.027:190.43]
set title 'SMC-PSO (ours): tau_3 (N m) (peak 2.7e+03 clipped)'
plot '../traces/smc-pso.csv' using 't_s':'tau_yaw_Nm' with lines lw 1.0 lc rgb '#1f77b4' dt 1
set yrange [437.656:932.39]
set title 'STA-PSO (ours): tau_1 (N) (peak 1.1e+05 clipped)'
plot '../traces/sta-pso.csv' using 't_s':'tau_surge_N' with lines lw 1.0 lc rgb '#2ca02c' dt 1
set yrange [-637.881:910.722]
set title 'STA-PSO (ours): tau_2 (N) (peak 2.6e+05 clipped)'
plot '../traces/sta-pso.csv' using 't_s':'tau_sway_N' with lines lw 1.0 lc rgb '#2ca02c' dt 1
set yrange [-176.946:127.439]
set title 'STA-PSO (ours): tau_3 (N m) (peak 3.4e+04 clipped)'
plot '../traces/sta-pso.csv' using 't_s':'tau_yaw_Nm' with lines lw 1.0 lc rgb '#2ca02c' dt 1
set yrange [-3534.17:-2311.14]
set title 'FSMC-PSO (ours): tau_1 (N) (peak 2.2e+04 clipped)'
plot '../traces/fsmc-pso.csv' using 't_s':'tau_surge_N' with lines lw 1.0 lc rgb '#d62728' dt 1
set yrange [-15185.6:-13367.9]
set title 'FSMC-PSO (ours): tau_2 (N) (peak 3.1e+04 clipped)'
plot '../traces/fsmc-pso.csv' using 't_s':'tau_sway_N' with lines lw 1.0 lc rgb '#d62728' dt 1
set yrange [3935.34:4233.37]
set title 'FSMC-PSO (ours): tau_3 (N m) (peak 8.1e+03 clipped)'
plot '../traces/fsmc-pso.csv' using 't_s':'tau_yaw_Nm' with lines lw 1.0 lc rgb '#d62728' dt 1
unset multiplot
unset output
