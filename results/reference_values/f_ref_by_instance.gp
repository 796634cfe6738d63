set terminal pngcairo size 2240,480 font 'Sans,10'
set output 'f_ref_by_instance.png'
set datafile separator ','
set termoption noenhanced
set multiplot layout 1,4 title 'Reference values f_ref per instance (filled: final; open: provisional, a CRS2 run at 5000 not made yet)'
set logscale y
set grid
set xlabel 'instance'
set ylabel 'f_ref (objective, log scale)'
set key top left
set xtics 1
set title 'paper'
set xrange [0.5:15.5]
plot 'f_ref_by_instance.csv' using 3:((strcol(1) eq 'paper' && strcol(2) eq 'smc') ? $4 : 1/0) with lines lc rgb '#1f77b4' title 'smc', \
     '' using 3:((strcol(1) eq 'paper' && strcol(2) eq 'smc' && strcol(5) eq 'final') ? $4 : 1/0) with points pt 7 lc rgb '#1f77b4' notitle, \
     '' using 3:((strcol(1) eq 'paper' && strcol(2) eq 'smc' && strcol(5) eq 'provisional') ? $4 : 1/0) with points pt 6 lc rgb '#1f77b4' notitle, \
     'f_ref_by_instance.csv' using 3:((strcol(1) eq 'paper' && strcol(2) eq 'sta') ? $4 : 1/0) with lines lc rgb '#d62728' title 'sta', \
     '' using 3:((strcol(1) eq 'paper' && strcol(2) eq 'sta' && strcol(5) eq 'final') ? $4 : 1/0) with points pt 7 lc rgb '#d62728' notitle, \
     '' using 3:((strcol(1) eq 'paper' && strcol(2) eq 'sta' && strcol(5) eq 'provisional') ? $4 : 1/0) with points pt 6 lc rgb '#d62728' notitle, \
     'f_ref_by_instance.csv' using 3:((strcol(1) eq 'paper' && strcol(2) eq 'fsmc') ? $4 : 1/0) with lines lc rgb '#2ca02c' title 'fsmc', \
     '' using 3:((strcol(1) eq 'paper' && strcol(2) eq 'fsmc' && strcol(5) eq 'final') ? $4 : 1/0) with points pt 7 lc rgb '#2ca02c' notitle, \
     '' using 3:((strcol(1) eq 'paper' && strcol(2) eq 'fsmc' && strcol(5) eq 'provisional') ? $4 : 1/0) with points pt 6 lc rgb '#2ca02c' notitle, \
     'f_ref_by_instance.csv' using 3:((strcol(1) eq 'paper' && strcol(2) eq 'pid') ? $4 : 1/0) with lines lc rgb '#9467bd' title 'pid', \
     '' using 3:((strcol(1) eq 'paper' && strcol(2) eq 'pid' && strcol(5) eq 'final') ? $4 : 1/0) with points pt 7 lc rgb '#9467bd' notitle, \
     '' using 3:((strcol(1) eq 'paper' && strcol(2) eq 'pid' && strcol(5) eq 'provisional') ? $4 : 1/0) with points pt 6 lc rgb '#9467bd' notitle
set title 'realistic'
set xrange [0.5:15.5]
plot 'f_ref_by_instance.csv' using 3:((strcol(1) eq 'realistic' && strcol(2) eq 'smc') ? $4 : 1/0) with lines lc rgb '#1f77b4' title 'smc', \
     '' using 3:((strcol(1) eq 'realistic' && strcol(2) eq 'smc' && strcol(5) eq 'final') ? $4 : 1/0) with points pt 7 lc rgb '#1f77b4' notitle, \
     '' using 3:((strcol(1) eq 'realistic' && strcol(2) eq 'smc' && strcol(5) eq 'provisional') ? $4 : 1/0) with points pt 6 lc rgb '#1f77b4' notitle, \
     'f_ref_by_instance.csv' using 3:((strcol(1) eq 'realistic' && strcol(2) eq 'sta') ? $4 : 1/0) with lines lc rgb '#d62728' title 'sta', \
     '' using 3:((strcol(1) eq 'realistic' && strcol(2) eq 'sta' && strcol(5) eq 'final') ? $4 : 1/0) with points pt 7 lc rgb '#d62728' notitle, \
     '' using 3:((strcol(1) eq 'realistic' && strcol(2) eq 'sta' && strcol(5) eq 'provisional') ? $4 : 1/0) with points pt 6 lc rgb '#d62728' notitle, \
     'f_ref_by_instance.csv' using 3:((strcol(1) eq 'realistic' && strcol(2) eq 'fsmc') ? $4 : 1/0) with lines lc rgb '#2ca02c' title 'fsmc', \
     '' using 3:((strcol(1) eq 'realistic' && strcol(2) eq 'fsmc' && strcol(5) eq 'final') ? $4 : 1/0) with points pt 7 lc rgb '#2ca02c' notitle, \
     '' using 3:((strcol(1) eq 'realistic' && strcol(2) eq 'fsmc' && strcol(5) eq 'provisional') ? $4 : 1/0) with points pt 6 lc rgb '#2ca02c' notitle, \
     'f_ref_by_instance.csv' using 3:((strcol(1) eq 'realistic' && strcol(2) eq 'pid') ? $4 : 1/0) with lines lc rgb '#9467bd' title 'pid', \
     '' using 3:((strcol(1) eq 'realistic' && strcol(2) eq 'pid' && strcol(5) eq 'final') ? $4 : 1/0) with points pt 7 lc rgb '#9467bd' notitle, \
     '' using 3:((strcol(1) eq 'realistic' && strcol(2) eq 'pid' && strcol(5) eq 'provisional') ? $4 : 1/0) with points pt 6 lc rgb '#9467bd' notitle
set title 'realistic_effort'
set xrange [0.5:15.5]
plot 'f_ref_by_instance.csv' using 3:((strcol(1) eq 'realistic_effort' && strcol(2) eq 'smc') ? $4 : 1/0) with lines lc rgb '#1f77b4' title 'smc', \
     '' using 3:((strcol(1) eq 'realistic_effort' && strcol(2) eq 'smc' && strcol(5) eq 'final') ? $4 : 1/0) with points pt 7 lc rgb '#1f77b4' notitle, \
     '' using 3:((strcol(1) eq 'realistic_effort' && strcol(2) eq 'smc' && strcol(5) eq 'provisional') ? $4 : 1/0) with points pt 6 lc rgb '#1f77b4' notitle, \
     'f_ref_by_instance.csv' using 3:((strcol(1) eq 'realistic_effort' && strcol(2) eq 'sta') ? $4 : 1/0) with lines lc rgb '#d62728' title 'sta', \
     '' using 3:((strcol(1) eq 'realistic_effort' && strcol(2) eq 'sta' && strcol(5) eq 'final') ? $4 : 1/0) with points pt 7 lc rgb '#d62728' notitle, \
     '' using 3:((strcol(1) eq 'realistic_effort' && strcol(2) eq 'sta' && strcol(5) eq 'provisional') ? $4 : 1/0) with points pt 6 lc rgb '#d62728' notitle, \
     'f_ref_by_instance.csv' using 3:((strcol(1) eq 'realistic_effort' && strcol(2) eq 'fsmc') ? $4 : 1/0) with lines lc rgb '#2ca02c' title 'fsmc', \
     '' using 3:((strcol(1) eq 'realistic_effort' && strcol(2) eq 'fsmc' && strcol(5) eq 'final') ? $4 : 1/0) with points pt 7 lc rgb '#2ca02c' notitle, \
     '' using 3:((strcol(1) eq 'realistic_effort' && strcol(2) eq 'fsmc' && strcol(5) eq 'provisional') ? $4 : 1/0) with points pt 6 lc rgb '#2ca02c' notitle, \
     'f_ref_by_instance.csv' using 3:((strcol(1) eq 'realistic_effort' && strcol(2) eq 'pid') ? $4 : 1/0) with lines lc rgb '#9467bd' title 'pid', \
     '' using 3:((strcol(1) eq 'realistic_effort' && strcol(2) eq 'pid' && strcol(5) eq 'final') ? $4 : 1/0) with points pt 7 lc rgb '#9467bd' notitle, \
     '' using 3:((strcol(1) eq 'realistic_effort' && strcol(2) eq 'pid' && strcol(5) eq 'provisional') ? $4 : 1/0) with points pt 6 lc rgb '#9467bd' notitle
set title 'robust'
set xrange [0.5:3.5]
plot 'f_ref_by_instance.csv' using 3:((strcol(1) eq 'robust' && strcol(2) eq 'smc') ? $4 : 1/0) with lines lc rgb '#1f77b4' title 'smc', \
     '' using 3:((strcol(1) eq 'robust' && strcol(2) eq 'smc' && strcol(5) eq 'final') ? $4 : 1/0) with points pt 7 lc rgb '#1f77b4' notitle, \
     '' using 3:((strcol(1) eq 'robust' && strcol(2) eq 'smc' && strcol(5) eq 'provisional') ? $4 : 1/0) with points pt 6 lc rgb '#1f77b4' notitle, \
     'f_ref_by_instance.csv' using 3:((strcol(1) eq 'robust' && strcol(2) eq 'sta') ? $4 : 1/0) with lines lc rgb '#d62728' title 'sta', \
     '' using 3:((strcol(1) eq 'robust' && strcol(2) eq 'sta' && strcol(5) eq 'final') ? $4 : 1/0) with points pt 7 lc rgb '#d62728' notitle, \
     '' using 3:((strcol(1) eq 'robust' && strcol(2) eq 'sta' && strcol(5) eq 'provisional') ? $4 : 1/0) with points pt 6 lc rgb '#d62728' notitle, \
     'f_ref_by_instance.csv' using 3:((strcol(1) eq 'robust' && strcol(2) eq 'fsmc') ? $4 : 1/0) with lines lc rgb '#2ca02c' title 'fsmc', \
     '' using 3:((strcol(1) eq 'robust' && strcol(2) eq 'fsmc' && strcol(5) eq 'final') ? $4 : 1/0) with points pt 7 lc rgb '#2ca02c' notitle, \
     '' using 3:((strcol(1) eq 'robust' && strcol(2) eq 'fsmc' && strcol(5) eq 'provisional') ? $4 : 1/0) with points pt 6 lc rgb '#2ca02c' notitle, \
     'f_ref_by_instance.csv' using 3:((strcol(1) eq 'robust' && strcol(2) eq 'pid') ? $4 : 1/0) with lines lc rgb '#9467bd' title 'pid', \
     '' using 3:((strcol(1) eq 'robust' && strcol(2) eq 'pid' && strcol(5) eq 'final') ? $4 : 1/0) with points pt 7 lc rgb '#9467bd' notitle, \
     '' using 3:((strcol(1) eq 'robust' && strcol(2) eq 'pid' && strcol(5) eq 'provisional') ? $4 : 1/0) with points pt 6 lc rgb '#9467bd' notitle
unset multiplot
