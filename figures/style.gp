# The one style every figure shares: terminal (PDF or PNG, same size and fonts), how a table is read (tab
# separated, a header line of column names, '#' lines describing the columns), the symbol of each series
# (the original's: + arrested LS, x jammed LS, open circle experiments, * JT; no simulated series uses the
# circle), and helpers to pick one series out of a table. Each figure script loads this first; the workflow
# sets table, out and term (plot rule), and dataonly=1 for the overlap check's second rendering.
# Sizes are the printed ones: the paper includes each figure at no less than its natural width, so 8 pt
# here is 8 pt or more on paper (tests/figures/check_print_size.sh).
if (!exists("term")) term = "pdf"
if (!exists("width")) width = 3.4
if (!exists("height")) height = 2.6
if (!exists("dataonly")) dataonly = 0
if (term eq "pdf") {
  set terminal pdfcairo enhanced color font "Helvetica,9" size width, height linewidth 1
} else {
  # 200 pixels per inch, drawn as the PDF rasterized at 200 per inch looks (the overlap check relies on it):
  # measured, cairo's PNG text needs x1.38, its points x2.8 and its lines x1.5 to match the PDF's.
  set terminal pngcairo enhanced color font "Helvetica,9" size width*200, height*200 fontscale 1.38 pointscale 2.8 linewidth 1.5
}
set output out
set datafile separator "\t"
set datafile columnheaders
set datafile missing "NaN"
set encoding utf8
set border lw 0.8
set tics nomirror out scale 0.6

set mxtics 2
set mytics 2
set xlabel "packing fraction {/Symbol r}  (1)"
# Keys never sit on the data: one row above the plotting area (the margins are fixed, so the data-only
# rendering has the same layout).
key_above = "set key at screen 0.5, screen 0.995 center top horizontal maxrows 1 reverse Left samplen 1.2 width 0.5 font ',8'"
eval key_above

# The overlap check renders a figure twice, whole and with dataonly=1; `eval strip` before each plot
# removes the key and every label there, and nothing else, so the pixels they add can be compared with the
# data's (tests/figures/check_overlap.py).
strip = dataonly ? "unset key; unset label" : ""

# Series: colour and symbol (pt 1 +, 2 x, 3 *, 6 open circle, 5 filled square).
set style line 1 lc rgb "#009E73" pt 1 ps 0.5 lw 1.0   # ls_arrested
set style line 2 lc rgb "#0072B2" pt 2 ps 0.5 lw 1.0   # ls_jammed
set style line 3 lc rgb "#D55E00" pt 3 ps 0.5 lw 1.0   # jt
set style line 4 lc rgb "#000000" pt 6 ps 0.7 lw 1.0   # experiment: the circle is the experiments' alone
set style line 5 lc rgb "#CC79A7" pt 5 ps 0.5 lw 1.0   # poisson
set style line 9 lc rgb "#999999" dt 2 lw 0.8          # reference lines
set style line 10 lc rgb "#B8B8B8"                     # reference bands (a range the original quotes), drawn
# in front, translucent: a point over its error bar has a white disc that would show on an opaque band
# A palette for lines of one family (each N, each cutoff, each q); symbols other than the experiments'.
array family[8] = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000", "#F0E442"]
array family_pt[8] = [2, 1, 4, 8, 10, 12, 3, 14]

# One series' value of a column, NaN on the other series' rows (gnuplot skips NaN points).
is(s) = strcol("series") eq s
pick(s, name) = is(s) ? column(name) : NaN
# The same, keeping only rows where column `key` equals v (each N of a global table, each cutoff).
pickwhere(s, key, v, name) = (is(s) && abs(column(key) - v) <= 1e-9 * abs(v)) ? column(name) : NaN

# The series of the packing-fraction figures, in the original's order (its Fig. 1 caption, then JT of its
# Fig. 5): `plot for [i = 1:4] table using (pick(series[i], "rho")):...  ls series_ls[i] title series_title[i]`.
array series[4] = ["ls_arrested", "ls_jammed", "experiment", "jt"]
array series_ls[4] = [1, 2, 4, 3]
array series_title[4] = ["LS arrested", "LS jammed", "experiment", "JT"]

# The RLP and RCP lines (set by the workflow from the config: lines.rlp, lines.rcp), each named just above
# the plotting area, where no data can be.
if (!exists("rlp")) rlp = 0.555
if (!exists("rcp")) rcp = 0.645
mark_transitions = sprintf("set arrow 101 from %g, graph 0 to %g, graph 1 nohead ls 9 front; set arrow 102 from %g, graph 0 to %g, graph 1 nohead ls 9 front; set label 101 'RLP' at %g, graph 1 offset 0, 0.8 center font ',8' tc rgb '#666666'; set label 102 'RCP' at %g, graph 1 offset 0, 0.8 center font ',8' tc rgb '#666666'", rlp, rlp, rcp, rcp, rlp, rcp)
