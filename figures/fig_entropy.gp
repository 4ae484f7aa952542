# Entropy per grain S = k [1 + ln((Vbar - Vmin)/(k Lambda^3))] against the packing fraction, with Lambda = d:
# defined up to the term -k ln(Lambda^3/d^3), so only its shape and differences mean anything. Table:
# figures/fig_entropy.tsv. The paper: the accessible configurations decrease towards RCP.
load "figures/style.gp"
set ylabel "S / grain  ({/Symbol L} = d)"
set key bottom left
eval mark_transitions
plot table using (pick("ls_arrested", "rho")):"entropy":"entropy_se" with yerrorbars ls 1 title "LS arrested", \
     table using (pick("ls_jammed", "rho")):"entropy":"entropy_se" with yerrorbars ls 2 title "LS jammed", \
     table using (pick("jt", "rho")):"entropy":"entropy_se" with yerrorbars ls 3 title "JT", \
     table using (pick("experiment", "rho")):"entropy":"entropy_se" with yerrorbars ls 4 title "experiment"
