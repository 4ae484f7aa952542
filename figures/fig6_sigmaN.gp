# Fig. 6: rescaled global fluctuations sigma_v(N)/sqrt(N) of the total volume of independent jammed LS
# runs against the packing fraction, one series per N, with the local sigma_v of the Voronoi cells (the
# original's star). Table: figures/fig6_sigmaN.tsv. The paper: all N collapse; sigma_1 differs from the
# local sigma_v.
load "figures/style.gp"
set tmargin at screen 0.89
set ylabel "{/Symbol s}_v(N) / N^{1/2}  (d^3)"
set logscale y
n_sizes = words(sizes)
set xrange [0.545:0.665]  # jammed packings only: the RLP and RCP lines inside the frame
eval mark_transitions
eval strip
plot for [i = 1:n_sizes] table using (pickwhere("global", "n", real(word(sizes, i)), "rho")):"sigma":"sigma_se" \
       with yerrorbars lc rgb family[i] pt family_pt[i] ps 0.5 title sprintf("N = %s", word(sizes, i)), \
     table using (pick("local", "rho")):"sigma":"sigma_se" with yerrorbars lc rgb "#000000" pt 3 ps 0.6 \
       title "local {/Symbol s}_v"
