# Fig. 7: global k/N and global compactivity chi = sigma_v(N)^2/(mean V_tot - N Vmin) against the packing
# fraction for each N, with the local k and chi of the Voronoi cells. Table: figures/fig7_global.tsv. The
# paper: a global-k peak at RCP; local and global compactivity coincide there.
width = 6.3; height = 2.8
load "figures/style.gp"
set multiplot layout 1, 2 margins 0.08, 0.98, 0.15, 0.84 spacing 0.09, 0
n_sizes = words(sizes)
set xrange [0.545:0.665]  # jammed packings only: the RLP and RCP lines inside the frame
set title "(a) k" font ",9" offset 0, 0.7
set ylabel "k_{glob} / N,  k_{local}  (1)"
eval mark_transitions
eval strip
plot for [i = 1:n_sizes] table using (pickwhere("global", "n", real(word(sizes, i)), "rho")):"k":"k_se" \
       with yerrorbars lc rgb family[i] pt family_pt[i] ps 0.5 title sprintf("N = %s", word(sizes, i)), \
     table using (pick("local", "rho")):"k":"k_se" with yerrorbars lc rgb "#000000" pt 3 ps 0.6 title "local"
unset key
set title "(b) compactivity" font ",9" offset 0, 0.7
set ylabel "{/Symbol c}  (d^3)"
set logscale y
unset label
eval mark_transitions
eval strip
plot for [i = 1:n_sizes] table using (pickwhere("global", "n", real(word(sizes, i)), "rho")):"chi":"chi_se" \
       with yerrorbars lc rgb family[i] pt family_pt[i] ps 0.5 notitle, \
     table using (pick("local", "rho")):"chi":"chi_se" with yerrorbars lc rgb "#000000" pt 3 ps 0.6 notitle
unset multiplot
