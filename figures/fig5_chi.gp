# Fig. 5: compactivity chi = (Vbar - Vmin)/k against the packing fraction, including the JT packings that
# reach above RCP. Table: figures/fig5_chi.tsv.
load "figures/style.gp"
set ylabel "{/Symbol c}  (d^3)"
set logscale y
eval mark_transitions
plot table using (pick("ls_arrested", "rho")):"chi_moment":"chi_moment_se" with yerrorbars ls 1 title "LS arrested", \
     table using (pick("ls_jammed", "rho")):"chi_moment":"chi_moment_se" with yerrorbars ls 2 title "LS jammed", \
     table using (pick("jt", "rho")):"chi_moment":"chi_moment_se" with yerrorbars ls 3 title "JT", \
     table using (pick("experiment", "rho")):"chi_moment":"chi_moment_se" with yerrorbars ls 4 title "experiment"
