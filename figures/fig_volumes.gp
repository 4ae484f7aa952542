# Voronoi-volume distributions: the density of x = (V - Vmin)/(Vbar - Vmin) for one packing of each
# selected point (Poisson points, arrested and jammed LS, JT, experiment), with the k-gamma fits at the
# moment k (solid) and the maximum-likelihood k (dashed). Table: figures/fig_volumes.tsv.
width = 6.3; height = 4.4
load "figures/style.gp"
n_panels = words(panels)
set multiplot layout 2, (n_panels + 1) / 2 margins 0.08, 0.98, 0.09, 0.88 spacing 0.08, 0.15
set xlabel "(V - V_{min}) / (@^{\\_}V - V_{min})"
set ylabel "probability density  (1)"
set logscale y
set yrange [1e-4:*]
set xrange [0:4]
sel(s, name) = (strcol("selector") eq s && strcol("status") eq "ok") ? column(name) : NaN
# Each sample in its series' symbol and colour (style.gp); the fits in grey and black, one key above.
series_of(s) = s[1:strstrt(s.":", ":") - 1]
ls_of(s) = series_of(s) eq "poisson" ? 5 : series_of(s) eq "ls_arrested" ? 1 : series_of(s) eq "ls_jammed" ? 2 : series_of(s) eq "jt" ? 3 : 4
do for [i = 1:n_panels] {
  s = word(panels, i)
  set title s font ",8" noenhanced
  if (i == 1) { eval key_above } else { unset key }
  eval strip
  plot table using (sel(s, "x")):"density":"density_se" with yerrorbars ls ls_of(s) ps 0.4 title "histogram (series symbol)", \
       table using (sel(s, "x")):"fit_moment" with lines lc rgb "#555555" lw 1.2 title "k-gamma, moment k", \
       table using (sel(s, "x")):"fit_mle" with lines lc rgb "#000000" dt 2 lw 1.2 title "k-gamma, ML k"
}
unset multiplot
