# Fig. 4: k = (Vbar - Vmin)^2 / sigma_v^2 against the packing fraction, with the Poisson value at rho = 0
# (Gilbert 1962: 5.586) and an inset of the jammed range. Table: figures/fig4_k.tsv.
width = 3.4; height = 2.8
load "figures/style.gp"
set multiplot
set ylabel "k"
set key bottom right
set xrange [-0.02:0.72]
set yrange [0:*]
plot table using (pick("poisson", "rho")):"k_moment":"k_moment_se" with yerrorbars ls 5 title "Poisson", \
     table using (pick("ls_arrested", "rho")):"k_moment":"k_moment_se" with yerrorbars ls 1 title "LS arrested", \
     table using (pick("ls_jammed", "rho")):"k_moment":"k_moment_se" with yerrorbars ls 2 title "LS jammed", \
     table using (pick("jt", "rho")):"k_moment":"k_moment_se" with yerrorbars ls 3 title "JT", \
     table using (pick("experiment", "rho")):"k_moment":"k_moment_se" with yerrorbars ls 4 title "experiment", \
     5.586 with lines ls 9 notitle
# Inset: the jammed range, where the paper sees k between 11 and 15 and a drop above RCP.
set origin 0.16, 0.52
set size 0.42, 0.42
set xrange [0.54:0.70]
set yrange [*:*]
set xtics 0.05 font ",7"
set ytics font ",7"
unset xlabel
unset ylabel
unset key
set object 1 rectangle from graph 0, graph 0 to graph 1, graph 1 behind fc rgb "white" fs solid noborder
eval mark_transitions
plot table using (pick("ls_jammed", "rho")):"k_moment":"k_moment_se" with yerrorbars ls 2, \
     table using (pick("jt", "rho")):"k_moment":"k_moment_se" with yerrorbars ls 3, \
     table using (pick("experiment", "rho")):"k_moment":"k_moment_se" with yerrorbars ls 4
unset multiplot
