# Fig. 1: fractions p(q) of neighbour pairs with q = 2..5 common neighbours (cutoff 1.255 d) against the
# packing fraction, one panel per q. Table: figures/fig1_pq.tsv (one row per point; mean and standard
# error over replicate packings). No Poisson points: p(q) has no finite rho -> 0 value.
width = 6.8; height = 4.8
load "figures/style.gp"
set multiplot layout 2, 2
do for [q = 2:5] {
  p = sprintf("p%d", q)
  e = sprintf("p%d_se", q)
  set ylabel sprintf("p(%d)", q)
  if (q == 2) { set key top right } else { unset key }
  eval mark_transitions
  plot table using (pick("ls_arrested", "rho")):(column(p)):(column(e)) with yerrorbars ls 1 title "LS arrested", \
       table using (pick("ls_jammed", "rho")):(column(p)):(column(e)) with yerrorbars ls 2 title "LS jammed", \
       table using (pick("jt", "rho")):(column(p)):(column(e)) with yerrorbars ls 3 title "JT", \
       table using (pick("experiment", "rho")):(column(p)):(column(e)) with yerrorbars ls 4 title "experiment"
}
unset multiplot
