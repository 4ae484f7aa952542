# Fig. 3: standard deviation sigma_v of the Voronoi volumes against the packing fraction. Table:
# figures/fig3_sigma.tsv. The paper: abrupt changes at RLP and RCP within a decreasing trend.
load "figures/style.gp"
set ylabel "{/Symbol s}_v  (d^3)"
set logscale y
eval mark_transitions
plot table using (pick("ls_arrested", "rho")):"sigma_v":"sigma_v_se" with yerrorbars ls 1 title "LS arrested", \
     table using (pick("ls_jammed", "rho")):"sigma_v":"sigma_v_se" with yerrorbars ls 2 title "LS jammed", \
     table using (pick("jt", "rho")):"sigma_v":"sigma_v_se" with yerrorbars ls 3 title "JT", \
     table using (pick("experiment", "rho")):"sigma_v":"sigma_v_se" with yerrorbars ls 4 title "experiment"
