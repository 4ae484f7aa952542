# Where methods fail: (a) Voronoi cells of a jittered FCC lattice wrong or missing, granpack against
# Debian's voro++ (an unjittered lattice is drawn at the left edge); (b) one LS trajectory stopped at
# increasing reduced pressure: the overlap removed before storing (round-off at contact, d; zero is drawn at
# the bottom edge) and the density; (c) JT final density against the contraction rate.
# Table: figures/fig_stability.tsv; the verdicts are in results/tables/stability.tsv.
width = 7.2; height = 2.5
load "figures/style.gp"
set multiplot layout 1, 3
at(panel, method, name) = (strcol("panel") eq panel && strcol("method") eq method) ? column(name) : NaN
ok(panel, name) = (strcol("panel") eq panel && strcol("status") eq "ok") ? column(name) : NaN
bad(panel, name) = (strcol("panel") eq panel && strcol("status") ne "ok") ? column(name) : NaN
zero_at = 1e-16
jit(x) = (x != x) ? NaN : (x > 0 ? x : zero_at)

set title "(a) Voronoi, FCC + jitter" font ",9"
set logscale x
set format x "10^{%T}"
set xtics 100 add ("0" zero_at)
set xlabel "jitter (d)"
set ylabel "cells wrong or missing"
set yrange [-0.5:*]
set key top left
plot table using (jit(at("voronoi", "granpack voronoi", "x"))):"y" with linespoints lc rgb family[1] pt 2 title "granpack", \
     table using (jit(at("voronoi", "voro++ 0.4.6 (Debian)", "x"))):"y" with linespoints lc rgb family[2] pt 6 title "voro++", \
     table using (jit(bad("voronoi", "x"))):(-0.25) with points lc rgb "#D55E00" pt 7 title "granpack failed"
set title "(b) LS near jamming" font ",9"
set xtics auto
set xlabel "--max-pressure"
set ylabel "overlap removed  (d)"
set logscale y
set format y "10^{%T}"
set yrange [1e-18:1e-6]
atleast(v) = v > 1e-18 ? v : 1e-18
set y2label "{/Symbol f}"
set y2tics nomirror
set key bottom left
plot table using (ok("ls", "x")):(atleast(column("y"))) with linespoints lc rgb family[1] pt 2 title "overlap", \
     table using (ok("ls", "x")):"y2" axes x1y2 with linespoints lc rgb family[2] pt 6 title "{/Symbol f}", \
     table using (bad("ls", "x")):(1e-17) with points lc rgb "#D55E00" pt 7 title "failed"
set title "(c) JT against contraction rate" font ",9"
unset y2label
unset y2tics
unset logscale y
set format y "%g"
set yrange [*:*]
set xlabel "contraction rate C"
set ylabel "{/Symbol f}"
set key top right
plot table using (ok("jt", "x")):"y" with linespoints lc rgb family[3] pt 3 title "final {/Symbol f}", \
     table using (bad("jt", "x")):(0.5) with points lc rgb "#D55E00" pt 7 title "failed"
unset multiplot
