# Voronoi-volume distributions: the density of x = (V - Vmin)/(Vbar - Vmin) for one packing of each
# selected point (Poisson points, arrested and jammed LS, JT, experiment), with the k-gamma fits at the
# moment k (solid) and the maximum-likelihood k (dashed). Table: figures/fig_volumes.tsv.
width = 7.0; height = 4.2
load "figures/style.gp"
n_panels = words(panels)
set multiplot layout 2, (n_panels + 1) / 2
set xlabel "(V - V_{min}) / (@^{\\_}V - V_{min})"
set ylabel "density"
set logscale y
set yrange [1e-4:*]
set xrange [0:4]
sel(s, name) = (strcol("selector") eq s && strcol("status") eq "ok") ? column(name) : NaN
do for [i = 1:n_panels] {
  s = word(panels, i)
  set title s font ",8" noenhanced
  plot table using (sel(s, "x")):"density":"density_se" with yerrorbars lc rgb family[1] pt 7 ps 0.3 notitle, \
       table using (sel(s, "x")):"fit_moment" with lines lc rgb family[2] lw 1.2 title "k moment", \
       table using (sel(s, "x")):"fit_mle" with lines lc rgb family[3] dt 2 lw 1.2 title "k ML"
}
unset multiplot
