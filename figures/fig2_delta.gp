# Fig. 2: Delta = p(3)p(5)/(p(2)p(4)) against the packing fraction, with the RLP and RCP lines. Table:
# figures/fig2_delta.tsv. The paper: sharp changes at RLP (~0.555) and RCP (~0.645).
load "figures/style.gp"
set ylabel "{/Symbol D} = p(3)p(5) / p(2)p(4)"
set key top left
eval mark_transitions
plot table using (pick("ls_arrested", "rho")):"delta":"delta_se" with yerrorbars ls 1 title "LS arrested", \
     table using (pick("ls_jammed", "rho")):"delta":"delta_se" with yerrorbars ls 2 title "LS jammed", \
     table using (pick("jt", "rho")):"delta":"delta_se" with yerrorbars ls 3 title "JT", \
     table using (pick("experiment", "rho")):"delta":"delta_se" with yerrorbars ls 4 title "experiment"
