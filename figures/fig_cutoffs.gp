# Delta against the packing fraction for every neighbour cutoff of the sweep (1.05..1.4 d), every series
# pooled: the paper says the features hold across these cutoffs. Table: figures/fig_cutoffs.tsv.
width = 6.3; height = 2.9
load "figures/style.gp"
set multiplot layout 1, 2 margins 0.08, 0.98, 0.15, 0.82 spacing 0.09, 0
n_cut = words(cutoffs)
at(c, name) = (strcol("status") eq "ok" && abs(column("cutoff") - c) < 1e-9) ? column(name) : NaN
set xrange [0:0.75]
set ylabel "{/Symbol D}  (1)"
set logscale y
set key maxrows 1 samplen 0.8 width 0
eval mark_transitions
eval strip
plot for [i = 1:n_cut] table using (at(real(word(cutoffs, i)), "rho")):"delta":"delta_se" \
       with yerrorbars lc rgb family[(i - 1) % 8 + 1] pt family_pt[(i - 1) % 8 + 1] ps 0.5 title sprintf("%s d", word(cutoffs, i))
unset logscale y
set ylabel "p(4)  (1)"
unset key
unset label
eval mark_transitions
eval strip
plot for [i = 1:n_cut] table using (at(real(word(cutoffs, i)), "rho")):"p4":"p4_se" \
       with yerrorbars lc rgb family[(i - 1) % 8 + 1] pt family_pt[(i - 1) % 8 + 1] ps 0.5 notitle
unset multiplot
