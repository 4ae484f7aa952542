# Fig. 3: standard deviation sigma_v of the Voronoi volumes against the packing fraction. Table:
# figures/fig3_sigma.tsv. The paper: abrupt changes at RLP and RCP within a decreasing trend.
load "figures/style.gp"
set tmargin at screen 0.89
set xrange [0:0.75]
set ylabel "{/Symbol s}_v  (d^3)"
set logscale y
eval mark_transitions
eval strip
plot for [i = 1:4] table using (pick(series[i], "rho")):"sigma_v":"sigma_v_se" with yerrorbars ls series_ls[i] title series_title[i]
