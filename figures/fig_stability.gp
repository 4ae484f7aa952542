# Where methods fail, as small multiples: one column per method, one quantity per panel. Voronoi of a jittered
# FCC lattice, granpack against Debian's voro++: (a) cells wrong or missing, (d) the largest relative cell
# error with each method's tolerance (config stability.fcc.tolerance: above it a cell counts as wrong);
# an unjittered lattice is drawn at the left edge, "0". LS stopped at increasing reduced pressure: (b) the
# overlap removed before storing (round-off at contact; zero drawn at the bottom edge) with the 1e-9 d beyond
# which the stability table calls it an overlap, (e) the density. JT against the contraction rate: (c) the
# final density with RLP (below it the packing is not jammed), (f) the steps taken. A failed run is a red
# dot on the bottom edge. The dotted line in (b) and (e) is the default stop of jammed packings, 1e12. Table: figures/fig_stability.tsv; the verdicts are in results/tables/stability.tsv.
width = 6.3; height = 4.0
load "figures/style.gp"
if (!exists("tol_base")) tol_base = 1e-9
if (!exists("tol_voropp")) tol_voropp = 1e-6
if (!exists("tol_per_jitter")) tol_per_jitter = 100
overlap_limit = 1e-9  # d; aggregate_stability.py's "OVERLAP beyond 1e-9 d"
at(panel, method, name) = (strcol("panel") eq panel && strcol("method") eq method && strcol("status") eq "ok") ? column(name) : NaN
ok(panel, name) = (strcol("panel") eq panel && strcol("status") eq "ok") ? column(name) : NaN
bad(panel, name) = (strcol("panel") eq panel && strcol("status") ne "ok") ? column(name) : NaN
zero_at = 1e-17
jit(x) = (x != x) ? NaN : (x > 0 ? x : zero_at)
gp = "granpack voronoi"; vp = "voro++ 0.4.6 (Debian)"
red = "#CC0000"

set multiplot layout 2, 3 columnsfirst margins 0.09, 0.98, 0.10, 0.86 spacing 0.09, 0.13
unset key
# --- column 1: Voronoi ---------------------------------------------------------------------------------------
set logscale x
set format x "10^{%T}"
set xrange [3e-18:1e-5]
set xtics (sprintf("0") zero_at, "10^{-14}" 1e-14, "10^{-10}" 1e-10, "10^{-6}" 1e-6)
unset mxtics
set title "(a) Voronoi: wrong cells" font ",9"
unset xlabel
set ylabel "cells wrong or missing"
set yrange [-0.5:*]
# Whole cells, at a step that keeps the labels apart: 1 up to 10 wrong cells, then 5, 10, ... (every label at
# least 8 pt apart on a 1.4 in panel)
stats table using (ok("voronoi", "y")) nooutput name "WRONG"
wrong_max = (exists("WRONG_max") && WRONG_max == WRONG_max) ? WRONG_max : 1
wrong_step = wrong_max <= 10 ? 1 : wrong_max <= 50 ? 5 : wrong_max <= 100 ? 10 : 10 ** floor(log10(wrong_max) - 0.5)
set ytics 0, wrong_step
set mytics 1
# The method key, once, above the figure.
set key at screen 0.5, screen 0.995 center top horizontal maxrows 1 reverse Left samplen 2 width 0.5 font ",8"
eval strip
plot table using (jit(at("voronoi", gp, "x"))):"y" with linespoints lc rgb family[1] pt 2 ps 0.6 title "granpack", \
     table using (jit(at("voronoi", vp, "x"))):"y" with linespoints lc rgb family[2] pt 4 ps 0.6 title "voro++ 0.4.6 (Debian)", \
     NaN with lines lc rgb family[1] dt 2 title "tolerance (dashed)", \
     table using (jit(bad("voronoi", "x"))):(-0.4) with points lc rgb red pt 7 ps 0.6 title "failed run"
unset key
set title "(d) Voronoi: largest cell error" font ",9"
set xlabel "jitter  (d)"
set ylabel "largest |{/Symbol D}V| / V  (1)"
set logscale y
set format y "10^{%T}"
set yrange [1e-16:1]
set ytics 1e-15, 1e3 add ("1" 1) 
set mytics 1
eval strip
plot table using (jit(at("voronoi", gp, "x"))):(column("y2") > 0 ? column("y2") : NaN) with linespoints lc rgb family[1] pt 2 ps 0.6 notitle, \
     table using (jit(at("voronoi", vp, "x"))):(column("y2") > 0 ? column("y2") : NaN) with linespoints lc rgb family[2] pt 4 ps 0.6 notitle, \
     (x < 1e-16 ? tol_base : tol_base + tol_per_jitter * x) with lines lc rgb family[1] dt 2 notitle, \
     (x < 1e-16 ? tol_voropp : tol_voropp + tol_per_jitter * x) with lines lc rgb family[2] dt 2 notitle
# --- column 2: LS near jamming -------------------------------------------------------------------------------
set xrange [*:*]
set autoscale x
set xtics 1e4, 1e4
set arrow 202 from 1e12, graph 0 to 1e12, graph 1 nohead ls 9  # the default stop (the stability table's remedy)
set format x "10^{%T}"
unset xlabel
set title "(b) LS: overlap removed" font ",9"
set ylabel "overlap removed  (d)"
set yrange [1e-19:1e-6]
set ytics 1e-15, 1e3 add ("0" 1e-19)
atleast(v) = v > 1e-19 ? v : 1e-19
set arrow 201 from graph 0, first overlap_limit to graph 1, first overlap_limit nohead lc rgb red dt 2
eval strip
plot table using (ok("ls", "x")):(atleast(column("y"))) with linespoints lc rgb family[1] pt 2 ps 0.6 notitle, \
     table using (bad("ls", "x")):(2e-19) with points lc rgb red pt 7 ps 0.6 notitle
unset arrow 201
set title "(e) LS: density reached" font ",9"
set xlabel "--max-pressure  (reduced pressure)"
set ylabel "{/Symbol f}  (1)"
unset logscale y
set format y "%.4f"
set yrange [*:*]
set ytics autofreq
set mytics 2
eval strip
plot table using (ok("ls", "x")):"y2" with linespoints lc rgb family[1] pt 2 ps 0.6 notitle, \
     table using (bad("ls", "x")):(column("y2") == column("y2") ? column("y2") : NaN) with points lc rgb red pt 7 ps 0.6 notitle
# --- column 3: JT ----------------------------------------------------------------------------------------------
unset arrow 202
set xtics autofreq
set mxtics 1
unset xlabel
set title "(c) JT: final density" font ",9"
set format y "%g"
set ylabel "{/Symbol f}  (1)"
set yrange [0:0.7]
set ytics 0.1
set arrow 301 from graph 0, first rlp to graph 1, first rlp nohead ls 9
set label 301 "RLP" at graph 0.98, first rlp offset 0, -0.6 right font ",8" tc rgb "#666666"
eval strip
plot table using (ok("jt", "x")):"y" with linespoints lc rgb family[3] pt 3 ps 0.6 notitle, \
     table using (bad("jt", "x")):(0.01) with points lc rgb red pt 7 ps 0.6 notitle
unset arrow 301
unset label 301
set title "(f) JT: steps taken" font ",9"
set xlabel "contraction rate C  (1)"
set ylabel "steps"
set yrange [0:*]
set ytics autofreq
eval strip
plot table using (ok("jt", "x")):"y2" with linespoints lc rgb family[3] pt 3 ps 0.6 notitle
unset multiplot
