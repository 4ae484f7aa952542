# Fig. 4: k = (Vbar - Vmin)^2 / sigma_v^2 against the packing fraction: (a) the whole range, with the Poisson
# value at rho = 0 (Gilbert 1962: 5.586); (b) the jammed range the original's inset magnifies, beside rather
# than over the data. The grey band is the original's "between 11 and 15" for jammed packings, from RLP to
# RCP; in (a) the dotted line at the crystalline limit pi/sqrt(18) = 0.7405, where the original says k goes to
# zero. Table: figures/fig4_k.tsv.
width = 6.3; height = 3.0
load "figures/style.gp"
k_poisson = 5.586
set multiplot layout 1, 2 margins 0.08, 0.98, 0.14, 0.75 spacing 0.08, 0
set ylabel "k  (1)"
set key horizontal maxrows 2
set object 1 rectangle from rlp, 11 to rcp, 15 front fc ls 10 fs transparent solid 0.3 noborder
set title "(a) all packings" font ",9" offset 0, 0.7
set xrange [-0.02:0.76]
set yrange [0:*]
eval mark_transitions
rho_fcc = pi / sqrt(18)
set arrow 104 from rho_fcc, graph 0 to rho_fcc, graph 1 nohead ls 9 dt 3
set label 104 "FCC" at rho_fcc, graph 1 offset 0, 0.8 center font ",8" tc rgb "#666666"
set arrow 103 from graph 0, first k_poisson to graph 1, first k_poisson nohead ls 9
eval strip
plot table using (pick("poisson", "rho")):"k_moment":"k_moment_se" with yerrorbars ls 5 title "Poisson", \
     for [i = 1:4] table using (pick(series[i], "rho")):"k_moment":"k_moment_se" with yerrorbars ls series_ls[i] title series_title[i], \
     NaN with boxes fc ls 10 fs transparent solid 0.3 noborder title "original: jammed k 11-15", \
     NaN with lines ls 9 title "Poisson k = 5.586"
unset key
unset arrow 103
unset arrow 104
set title "(b) jammed range" font ",9" offset 0, 0.7
set xrange [0.54:0.70]
set xtics 0.05
set yrange [*:*]
unset label
eval mark_transitions
eval strip
plot for [i = 2:4] table using (pick(series[i], "rho")):"k_moment":"k_moment_se" with yerrorbars ls series_ls[i] notitle
unset multiplot
