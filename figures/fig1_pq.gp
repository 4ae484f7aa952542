# Fig. 1: fractions p(q) of neighbour pairs with q = 2..5 common neighbours (cutoff 1.255 d) against the
# packing fraction, one panel per q (the original's order). Table: figures/fig1_pq.tsv (one row per point;
# mean and standard error over replicate packings). No Poisson points: p(q) has no finite rho -> 0 value.
width = 6.3; height = 4.6
load "figures/style.gp"
set multiplot layout 2, 2 margins 0.09, 0.98, 0.09, 0.90 spacing 0.09, 0.11
set xrange [0:0.75]
do for [q = 2:5] {
  p = sprintf("p%d", q)
  e = sprintf("p%d_se", q)
  set ylabel sprintf("p(%d)  (1)", q)
  if (q <= 3) { unset xlabel } else { set xlabel "packing fraction {/Symbol r}  (1)" }
  if (q == 2) { eval key_above } else { unset key }
  unset label
  eval mark_transitions
  eval strip
  plot for [i = 1:4] table using (pick(series[i], "rho")):(column(p)):(column(e)) with yerrorbars ls series_ls[i] title series_title[i]
}
unset multiplot
