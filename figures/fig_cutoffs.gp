# Delta against the packing fraction for every neighbour cutoff of the sweep (1.05..1.4 d), every series
# pooled: the paper says the features hold across these cutoffs. Table: figures/fig_cutoffs.tsv.
width = 6.8; height = 2.8
load "figures/style.gp"
set multiplot layout 1, 2
n_cut = words(cutoffs)
at(c, name) = (strcol("status") eq "ok" && abs(column("cutoff") - c) < 1e-9) ? column(name) : NaN
set ylabel "{/Symbol D}"
set logscale y
set key top left font ",7"
eval mark_transitions
plot for [i = 1:n_cut] table using (at(real(word(cutoffs, i)), "rho")):"delta":"delta_se" \
       with yerrorbars lc rgb family[(i - 1) % 8 + 1] pt family_pt[(i - 1) % 8 + 1] ps 0.5 title sprintf("%s d", word(cutoffs, i))
unset logscale y
set ylabel "p(4)"
unset key
plot for [i = 1:n_cut] table using (at(real(word(cutoffs, i)), "rho")):"p4":"p4_se" \
       with yerrorbars lc rgb family[(i - 1) % 8 + 1] pt family_pt[(i - 1) % 8 + 1] ps 0.5 notitle
unset multiplot
