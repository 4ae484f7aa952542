# Fig. 2: Delta = p(3)p(5)/(p(2)p(4)) against the packing fraction, with the RLP and RCP lines. Table:
# figures/fig2_delta.tsv. The paper: sharp changes at RLP (~0.555) and RCP (~0.645).
load "figures/style.gp"
set tmargin at screen 0.89
set xrange [0:0.75]
set ylabel "{/Symbol D} = p(3)p(5) / p(2)p(4)  (1)"
eval mark_transitions
eval strip
plot for [i = 1:4] table using (pick(series[i], "rho")):"delta":"delta_se" with yerrorbars ls series_ls[i] title series_title[i]
