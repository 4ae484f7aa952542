# Entropy per grain S = k [1 + ln((Vbar - Vmin)/(k Lambda^3))] against the packing fraction, with Lambda = d:
# defined up to the term -k ln(Lambda^3/d^3), so only its shape and differences mean anything. Table:
# figures/fig_entropy.tsv. The paper: the accessible configurations decrease towards RCP.
load "figures/style.gp"
set tmargin at screen 0.89
set xrange [0:0.75]
set ylabel "S per grain  (k_B; {/Symbol L} = d)"
eval mark_transitions
eval strip
plot for [i = 1:4] table using (pick(series[i], "rho")):"entropy":"entropy_se" with yerrorbars ls series_ls[i] title series_title[i]
