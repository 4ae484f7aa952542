# Fig. 5: compactivity chi = (Vbar - Vmin)/k against the packing fraction, including the JT packings that
# reach above RCP. Table: figures/fig5_chi.tsv.
load "figures/style.gp"
set tmargin at screen 0.89
set xrange [0:0.75]
set ylabel "{/Symbol c}  (d^3)"
set logscale y
eval mark_transitions
eval strip
plot for [i = 1:4] table using (pick(series[i], "rho")):"chi_moment":"chi_moment_se" with yerrorbars ls series_ls[i] title series_title[i]
