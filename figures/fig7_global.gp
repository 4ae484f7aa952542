# Fig. 7: global k/N and global compactivity chi = sigma_v(N)^2/(mean V_tot - N Vmin) against the packing
# fraction for each N, with the local k and chi of the Voronoi cells. Table: figures/fig7_global.tsv. The
# paper: a global-k peak at RCP; local and global compactivity coincide there.
width = 6.8; height = 2.8
load "figures/style.gp"
set multiplot layout 1, 2
n_sizes = words(sizes)
set xrange [0.545:0.665]  # jammed packings only: the RLP and RCP lines inside the frame
set ylabel "k_{glob} / N,  k_{local}"
set key top left
eval mark_transitions
plot for [i = 1:n_sizes] table using (pickwhere("global", "n", real(word(sizes, i)), "rho")):"k":"k_se" \
       with yerrorbars lc rgb family[i] pt family_pt[i] ps 0.7 title sprintf("N = %s", word(sizes, i)), \
     table using (pick("local", "rho")):"k":"k_se" with yerrorbars lc rgb "#000000" pt 3 ps 0.8 title "local"
set ylabel "{/Symbol c}  (d^3)"
set logscale y
set key top right
plot for [i = 1:n_sizes] table using (pickwhere("global", "n", real(word(sizes, i)), "rho")):"chi":"chi_se" \
       with yerrorbars lc rgb family[i] pt family_pt[i] ps 0.7 title sprintf("N = %s", word(sizes, i)), \
     table using (pick("local", "rho")):"chi":"chi_se" with yerrorbars lc rgb "#000000" pt 3 ps 0.8 title "local"
unset multiplot
