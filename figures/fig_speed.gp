# Speed against accuracy: CPU time spent on one plotted point against the relative error it leaves
# (bootstrap standard error over replicates + |bias against the slowest rate / largest N / all runs|), for
# each choice the workflow makes; open symbols mark each profile's operating point. Table:
# results/timing/fig_speed.tsv (this run's own timings, outside the manifest).
width = 4.6; height = 3.2
load "figures/style.gp"
set logscale xy
set format x "10^{%T}"
set format y "10^{%T}"
set xlabel "CPU time per point (s)"
set ylabel "relative error left"
set key outside right top font ",7"
unset mxtics
unset mytics
m(choice, name) = (strcol("kind") eq "measured" && strcol("choice") eq choice && strcol("status") eq "ok") ? column(name) : NaN
op(profile, name) = (strcol("kind") eq "operating point: ".profile && strcol("status") eq "ok") ? column(name) : NaN
plot table using (m("growth_rate", "cpu_seconds")):"rel_error" with linespoints lc rgb family[1] pt 1 title "growth rate (arrested k)", \
     table using (m("n", "cpu_seconds")):"rel_error" with linespoints lc rgb family[2] pt 2 title "N (jammed k)", \
     table using (m("estimator_moment", "cpu_seconds")):"rel_error" with linespoints lc rgb family[3] pt 6 dt 2 title "moment k", \
     table using (m("estimator_mle", "cpu_seconds")):"rel_error" with linespoints lc rgb family[4] pt 4 dt 3 title "ML k", \
     table using (m("runs", "cpu_seconds")):"rel_error" with linespoints lc rgb family[5] pt 8 title "runs M ({/Symbol s}_v(N))", \
     table using (op("smoke", "cpu_seconds")):"rel_error" with points lc rgb "#000000" pt 65 ps 1.6 title "smoke", \
     table using (op("default", "cpu_seconds")):"rel_error" with points lc rgb "#000000" pt 66 ps 1.6 title "default", \
     table using (op("paper", "cpu_seconds")):"rel_error" with points lc rgb "#000000" pt 67 ps 1.6 title "paper"
